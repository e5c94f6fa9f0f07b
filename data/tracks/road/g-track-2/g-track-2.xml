<?xml version="1.0" encoding="UTF-8"?>
<!-- 
    file                 : g-track-2.xml
    created              : Sun Mar 19 00:18:38 CET 2000
    copyright            : (C) 2000 C. Guionneau
    email                : torcs@free.fr   
    version              : $Id: g-track-2.xml,v 1.9.2.1 2012/09/08 11:04:13 berniw Exp $                                  
-->

<!--    This program is free software; you can redistribute it and/or modify  -->
<!--    it under the terms of the GNU General Public License as published by  -->
<!--    the Free Software Foundation; either version 2 of the License, or     -->
<!--    (at your option) any later version.                                   -->

<!DOCTYPE params SYSTEM "../../../../src/libs/tgf/params.dtd" [
<!-- general definitions for tracks -->
<!ENTITY default-surfaces SYSTEM "../../../data/tracks/surfaces.xml">
<!ENTITY default-objects SYSTEM "../../../data/tracks/objects.xml">
]>

<params name="CG SPEEDWAY 2" type="trackdef" mode="mw">

  <section name="Header">
    <attstr name="name"              val="CG track 2"/>
    <attstr name="category"          val="road"/>
    <attnum name="version"           val="4"/>
    <attstr name="author"            val="CG"/>
    <attstr name="description"       val="High speed track"/>
  </section>



  <section name="Graphic">
    <attstr name="3d description" val="g-track-2.acc"/>
    <attstr name="background image" val="background.png"/>
  	<attnum name="background type" val="4"/>

    <attnum name="background color R" val="0.55"/>
    <attnum name="background color G" val="0.55"/>
    <attnum name="background color B" val="0.6"/>

    <attnum name="ambient color R" val="0.2"/>
    <attnum name="ambient color G" val="0.2"/>
    <attnum name="ambient color B" val="0.2"/>

    <attnum name="diffuse color R" val="1"/>
    <attnum name="diffuse color G" val="1"/>
    <attnum name="diffuse color B" val="1"/>

    <attnum name="specular color R" val="0.2"/>
    <attnum name="specular color G" val="0.2"/>
    <attnum name="specular color B" val="0.2"/>

    <attnum name="shininess" val="5"/>


    <attnum name="light position x" val="-10000"/>
    <attnum name="light position y" val="-10000"/>
    <attnum name="light position z" val="15000"/>

    <section name="Environment Mapping">
      <section name="general">
	<attstr name="env map image" val="env.png"/>
      </section>
    </section>

    <section name="Terrain Generation">
      <attnum name="track step" unit="m" val="20"/>
      <attnum name="border step" unit="m" val="60"/>
      <attnum name="border height" unit="m" val="20"/>
      <attnum name="border margin" unit="m" val="500"/>
      <attstr name="relief file" val="g-track-2-relief.ac"/>
      <attnum name="group size" val="100"/>

      <section name="Object Maps">
	<section name="map 1">
	  <attstr name="object map" val="object-map1.png"/>
	</section>
	<section name="map 2">
	  <attstr name="object map" val="object-map2.png"/>
	</section>
      </section>

    </section>

    <section name="Turn Marks">
      <attnum name="width" val="2.0" unit="m"/>
      <attnum name="height" val="2.0" unit="m"/>
      <attnum name="vertical space" val="1.0" unit="m"/>
      <attnum name="horizontal space" val="6.0" unit="m"/>
    </section>

  </section> <!-- Graphic -->




  <section name="Main Track">

    <attstr name="surface" val="gasphalt"/>
    <attnum name="width" unit="m" val="15.0"/>
    <attnum name="profil steps length" val="10" unit="m"/>
		<attnum name="raceline widthscale" val="1.5"/>
		<attnum name="raceline int" val="1.5"/>
		<attnum name="raceline ext" val="2"/>		

    <section name="Right Border">
      <attnum name="width" val="1.0"/>
      <attstr name="surface" val="g-conc-r"/>
      <attstr name="style" val="plan"/>
    </section>

    <section name="Right Side">
      <attstr name="surface"  val="as-pits"/>
      <attnum name="width"    val="15.0"/>
      <attstr name="banking type" in="level,tangent" val="tangent"/>
    </section>

    <section name="Left Border">
      <attnum name="width" val="1.0"/>
      <attstr name="surface" val="g-asphalt-r"/>
      <attstr name="style" val="plan"/>
    </section>

    <section name="Left Side">
      <attstr name="surface"  val="asphaltl"/>
      <attnum name="width"    val="5.0"/>
      <attstr name="banking type" in="level,tangent" val="tangent"/>
    </section>

    <section name="Pits">
      <attstr name="side"   val="right"/>
      <attstr name="entry"  val="segment line 6"/>
      <attstr name="start"  val="last segment"/>
      <attstr name="end"    val="start lane"/>
      <attstr name="exit"   val="s3"/>
      <attnum name="length" val="15" unit="m"/>
      <attnum name="width"  val="5" unit="m"/>
    </section>  <!-- PITS -->




    <section name="Track Segments">

      <!-- -->
      <section name="start lane">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="45"/>

	<section name="Right Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Right Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="5.0"/>	  
	  <attstr name="surface" val="barrierg1"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-asphalt-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Left Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="5.0"/>	
	  <attstr name="surface" val="barrierg1"/>  
	</section>
      </section>

      <!-- -->
      <section name="s3">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="55"/>

	<section name="Right Side">
	  <attstr name="surface" val="asphaltr"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-asphalt-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-asphalt-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>

      <!-- -->
      <section name="segment line1">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="86.01"/>
	<attnum name="z end" val="-4.0" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="20"/>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Right Side">
	  <attstr name="surface" val="asphaltr"/>
	  <attnum name="end width" val="5"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-asphalt-r"/>
	  <attstr name="style" val="plan"/>
        </section>
      </section>

      <!-- -->
      <section name="turn 1">
        <attstr name="type" val="rgt"/>
	<attnum name="radius" unit="m" val="200"/>
	<attnum name="arc" unit="deg" val="30"/>
	<attnum name="z end" val="-5.0" unit="m"/>
	<attnum name="profil steps" val="8"/>
	<attnum name="banking end" val="0" unit="deg"/>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Right Side">
	  <attstr name="surface" val="asphaltr"/>
	  <attnum name="end width" val="5"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-asphalt-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Right Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="1.0"/>	
	  <attstr name="surface" val="barrierg2"/>  
	</section>
      </section>

      <!-- -->
      <section name="segment line2">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="150"/>
	<attnum name="z end" val="-10" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="20"/>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Right Side">	
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Right Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>


      <!-- -->
      <section name="turn 2">
        <attstr name="type" val="rgt"/>
	<attnum name="radius" unit="m" val="90"/>
	<attnum name="arc" unit="deg" val="30"/>
	<attnum name="z end" val="-10" unit="m"/>
	<attnum name="profil steps" val="8"/>
	<attnum name="banking end" val="+3" unit="deg"/>

	<section name="Right Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="5"/>
	</section>

        <section name="Right Border">
	  <attstr name="surface" val="gcurb-5cm-r"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
	  <attnum name="width" val="1"/>
        </section>

	<section name="Left Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="1.0"/>	
	  <attstr name="surface" val="barrierg2"/>  
	</section>
      </section>

      <!-- -->
      <section name="segment line 3">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="150"/>
	<attnum name="z end" val="-12" unit="m"/>
	<attnum name="banking end" val="-6" unit="deg"/>
	<attnum name="profil steps" val="10"/>

	<section name="Left Side">
	  <attstr name="surface" val="gsand"/>
	  <attnum name="width" val="10"/>
	</section>

	<section name="Right Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-sand-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Right Side">
	  <attstr name="surface" val="gsand"/>
	  <attnum name="width" val="20"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-sand-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Right Barrier">
	  <attstr name="surface" val="gtire-wall"/>
	  <attstr name="style" val="wall"/>
	  <attnum name="width" val="2.0"/>
	  <attnum name="height" val="2.0"/>	  
	</section>
      </section>



      <!-- -->
      <section name="turn 3">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="100"/>
	<attnum name="arc" unit="deg" val="60"/>
	<attnum name="z end" val="-12" unit="m"/>
	<attnum name="banking end" val="-2" unit="deg"/>
	<attnum name="profil steps" val="20"/>

	<section name="Right Side">
	  <attstr name="surface" val="gsand"/>
	  <attnum name="width" val="20"/>
	</section>

	<section name="Right Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-sand-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Left Border">
	  <attstr name="surface" val="gcurb-5cm-l"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
	  <attnum name="width" val="1.0"/>
	</section>
      </section>

      <!-- -->
      <section name="turn 3b">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="60"/>
	<attnum name="arc" unit="deg" val="60"/>
	<attnum name="z end" val="-12" unit="m"/>
	<attnum name="banking end" val="-1" unit="deg"/>
	<attnum name="profil steps" val="20"/>

	<section name="Left Side">
	  <attnum name="width" val="3"/>
	  <attnum name="end width" val="6"/>
	  <attstr name="surface" val="gconcrete"/>
	</section>

	<section name="Left Border">
	  <attstr name="surface" val="gcurb-5cm-l"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
	  <attnum name="width" val="1.0"/>
	</section>

	<section name="Right Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="0"/>
	</section>

	<section name="Right Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>

      <!-- -->
      <section name="segment line 4">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="100"/>
	<attnum name="z end" val="-13" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="20"/>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="6"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Right Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="0"/>
	</section>

	<section name="Right Border">
	  <attstr name="surface" val="gcurb-5cm-r"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
	  <attnum name="width" val="1"/>
	</section>

	<section name="Right Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="1.0"/>	
	  <attstr name="surface" val="barrierg2"/>  
	</section>
      </section>

      <!-- -->
      <section name="turn 4">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="50"/>
	<attnum name="arc" unit="deg" val="60"/>
	<attnum name="z end" val="-13" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="8"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Right Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="6"/>
	</section>

	<section name="Left Border">
	  <attstr name="surface" val="gcurb-5cm-l"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
	</section>
      </section>

      <!-- -->
      <section name="segment line 5-1">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="100"/>
	<attnum name="z end" val="-6" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="20"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="25"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attnum name="end width" val="6"/>
	  <attstr name="surface" val="gconcrete"/>
	</section>

	<section name="Left Border">
	  <attstr name="surface" val="g-conc-r"/>
          <attnum name="width" val="1.0"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>

      <!-- -->
      <section name="segment line 5b">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="200"/>
	<attnum name="z end" val="-13" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="40"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="10"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="6"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>

      <!-- -->
      <section name="segment line 5bb">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="100"/>
	<attnum name="z end" val="-10" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="20"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="10"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="6"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>

      <!-- -->
      <section name="segment line 5c">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="100"/>
	<attnum name="z end" val="-10" unit="m"/>
	<attnum name="banking end" val="+1" unit="deg"/>
	<attnum name="profil steps" val="20"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="10"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="15"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Left Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="2.0"/>	
	  <attstr name="surface" val="barrierg3"/>  
	</section>
      </section>

      <!-- -->
      <section name="turn 4x">
        <attstr name="type" val="rgt"/>
	<attnum name="radius" unit="m" val="50"/>
	<attnum name="arc" unit="deg" val="60"/>
	<attnum name="z end" val="-10" unit="m"/>
	<attstr name="marks" val="50;100"/>
	<attnum name="banking end" val="+2" unit="deg"/>
	<attnum name="profil steps" val="8"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="25"/>
	</section>

	<section name="Right Border">
	  <attstr name="surface" val="gcurb-5cm-r"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
	  <attnum name="width" val="1"/>
	</section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="10"/>
	</section>
	
	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>

	<section name="Left Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="2.0"/>	
	  <attstr name="surface" val="barrierg3"/>  
	</section>
      </section>


      <!-- -->
      <section name="turn 5">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="50"/>
	<attnum name="arc" unit="deg" val="40"/>
	<attnum name="z end" val="-10" unit="m"/>
	<attnum name="banking end" val="-2" unit="deg"/>
	<attnum name="profil steps" val="8"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="15"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="8"/>
	</section>

	<section name="Left Border">
	  <attstr name="surface" val="gcurb-5cm-l"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
	  <attnum name="width" val="1"/>
	</section>

	<section name="Left Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="2.0"/>	
	  <attstr name="surface" val="barrierg3"/>  
	</section>
      </section>

      <!-- -->
      <section name="turn 6">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="90"/>
	<attnum name="arc" unit="deg" val="80"/>
	<attnum name="z end" val="-8" unit="m"/>
	<attnum name="banking end" val="-4" unit="deg"/>
	<attnum name="profil steps" val="15"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="15"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="8"/>
	</section>

	<section name="Left Border">
	  <attstr name="surface" val="gcurb-5cm-l"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
	  <attnum name="width" val="1"/>
	</section>

	<section name="Left Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="1.0"/>	
	  <attstr name="surface" val="barrierg2"/>  
	</section>
      </section>

      <!-- -->
      <section name="turn 7">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="150"/>
	<attnum name="arc" unit="deg" val="20"/>
	<attnum name="z end" val="-9" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="15"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="15"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="2"/>
	</section>

	<section name="Left Border">
	  <attstr name="surface" val="gcurb-5cm-l"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
	  <attnum name="width" val="1"/>
	</section>
      </section>

      <!-- -->
      <section name="turn 7b">
        <attstr name="type" val="rgt"/>
	<attnum name="radius" unit="m" val="150"/>
	<attnum name="arc" unit="deg" val="20"/>
	<attnum name="z end" val="-10" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="10"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="15"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="start width" val="2"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>

      <!-- -->
      <section name="segment line 51a">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="100"/>
	<attnum name="z end" val="-12" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="10"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="width" val="15"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="start width" val="5"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>

      <!-- -->
      <section name="segment line 51b">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="350"/>
	<attnum name="z end" val="-4" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="30"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="width" val="15"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attnum name="end width" val="5"/>
	  <attstr name="surface" val="gconcrete"/>
	</section>

        <section name="Left Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
        </section>
      </section>

      <!-- -->
      <section name="turn 8">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="150"/>
	<attnum name="arc" unit="deg" val="50"/>
	<attnum name="z end" val="-4" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="10"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="width" val="5"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attstr name="surface" val="gcurb-5cm-l"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
          <attnum name="width" val="1.0"/>
	</section>
      </section>

      <!-- -->
      <section name="turn 9">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="100"/>
	<attnum name="arc" unit="deg" val="30"/>
	<attnum name="z end" val="-4" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="8"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="5"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attstr name="surface" val="gcurb-5cm-l"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
          <attnum name="width" val="1.0"/>
	</section>
      </section>

      <!-- -->
      <section name="turn 10-3">
        <attstr name="type" val="rgt"/>
	<attnum name="radius" unit="m" val="100"/>
	<attnum name="arc" unit="deg" val="30"/>
	<attnum name="z end" val="-4" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="10"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Right Border">
	  <attstr name="surface" val="gcurb-5cm-r"/>
	  <attstr name="style" val="curb"/>
	  <attnum name="height" val="0.05"/>
          <attnum name="width" val="1.0"/>
	</section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="5"/>
	</section>

        <section name="Left Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
        </section>
      </section>

      <!-- -->
      <section name="segment line 5-2">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="147.90"/>
	<attnum name="z end" val="0" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="15"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="width" val="5"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="gconcrete"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>

      <!-- -->
      <section name="turn 10-1">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="100"/>
	<attnum name="arc" unit="deg" val="50"/>
	<attnum name="z end" val="0" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="30"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="45"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="asphaltl"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-asphalt-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>


      <!-- -->
      <section name="turn 10-1-1">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="100"/>
	<attnum name="arc" unit="deg" val="50"/>
	<attnum name="z end" val="0" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="30"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="45"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="asphaltl"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-asphalt-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>

      <!-- -->
      <section name="turn 10-2">
        <attstr name="type" val="lft"/>
	<attnum name="radius" unit="m" val="100"/>
	<attnum name="arc" unit="deg" val="30"/>
	<attnum name="z end" val="0" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="30"/>

	<section name="Right Side">
	  <attstr name="surface" val="ggrass"/>
	  <attnum name="end width" val="5"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-grass3-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="asphaltl"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	  <attnum name="width" val="1.0"/>
	  <attstr name="surface" val="g-asphalt-r"/>
	  <attstr name="style" val="plan"/>
	</section>
      </section>

      <!-- -->
      <section name="segment line 6">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="155"/>
	<attnum name="z end" val="0" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="15"/>

	<section name="Right Side">
	  <attstr name="surface" val="asphaltr"/>
	  <attnum name="width" val="15"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-asphalt-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="asphaltl"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	   <attnum name="width" val="1.0"/>
	   <attstr name="surface" val="g-asphalt-r"/>
	   <attstr name="style" val="plan"/>
        </section>

	<section name="Left Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="5.0"/>	
	  <attstr name="surface" val="barrierg1"/>  
	</section>
      </section>

      <!-- -->
      <section name="last segment">
        <attstr name="type" val="str"/>
	<attnum name="lg" unit="m" val="195"/>
	<attnum name="z end" val="0" unit="m"/>
	<attnum name="banking end" val="0" unit="deg"/>
	<attnum name="profil steps" val="15"/>

	<section name="Right Side">
	  <attstr name="surface" val="as-pits"/>
	  <attnum name="end width" val="15"/>
	</section>

        <section name="Right Border">
          <attnum name="width" val="1.0"/>
          <attstr name="surface" val="g-conc-r"/>
	  <attstr name="style" val="plan"/>
        </section>

	<section name="Left Side">
	  <attstr name="surface" val="asphaltl"/>
	  <attnum name="end width" val="5"/>
	</section>

	<section name="Left Border">
	   <attnum name="width" val="1.0"/>
	   <attstr name="surface" val="g-asphalt-r"/>
	   <attstr name="style" val="plan"/>
        </section>

	<section name="Left Barrier">
	  <attstr name="style" val="fence"/>
	  <attnum name="height" val="5.0"/>	
	  <attstr name="surface" val="barrierg1"/>  
	</section>

      </section>

    </section> <!-- Track segments -->
  </section> <!-- Main Track -->

  <section name="Cameras">
    <section name="cam 0">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="start lane"/>
      <attnum name="to right"  val="-10.0"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="4"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="last segment"/> <!-- included  -->
      <attstr name="fov end"   val="segment line1"/> <!-- excluded -->
    </section>

    <section name="cam 2">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="segment line1"/>
      <attnum name="to right"  val="-12.0"/>
      <attnum name="to start"  val="40"/>
      <attnum name="height"    val="4"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="s3"/> <!-- included  -->
      <attstr name="fov end"   val="segment line2"/> <!-- excluded -->
    </section>

    <section name="cam 3">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="segment line2"/>
      <attnum name="to right"  val="+20.0"/>
      <attnum name="to start"  val="75"/>
      <attnum name="height"    val="2"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="turn 1"/> <!-- included  -->
      <attstr name="fov end"   val="turn 2"/> <!-- excluded -->
    </section>

    <section name="cam 4">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="segment line 3"/>
      <attnum name="to right"  val="+20.0"/>
      <attnum name="to start"  val="75"/>
      <attnum name="height"    val="2"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="turn 2"/> <!-- included  -->
      <attstr name="fov end"   val="turn 3"/> <!-- excluded -->
    </section>

    <section name="cam 5">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="turn 3b"/>
      <attnum name="to right"  val="-20.0"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="2"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="turn 3"/> <!-- included  -->
      <attstr name="fov end"   val="segment line 4"/> <!-- excluded -->
    </section>

    <section name="cam 6">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="turn 4"/>
      <attnum name="to right"  val="-0.0"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="1.5"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="segment line 4"/> <!-- included  -->
      <attstr name="fov end"   val="segment line 5-1"/> <!-- excluded -->
    </section>

    <section name="cam 7">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="segment line 5b"/>
      <attnum name="to right"  val="-0.5"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="1.5"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="segment line 5-1"/> <!-- included  -->
      <attstr name="fov end"   val="segment line 5bb"/> <!-- excluded -->
    </section>

    <section name="cam 8">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="turn 4x"/>
      <attnum name="to right"  val="+20"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="2.5"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="segment line 5bb"/> <!-- included  -->
      <attstr name="fov end"   val="turn 4x"/> <!-- excluded -->
    </section>

    <section name="cam 9">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="turn 6"/>
      <attnum name="to right"  val="-15"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="2.0"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="turn 4x"/> <!-- included  -->
      <attstr name="fov end"   val="turn 7"/> <!-- excluded -->
    </section>

    <section name="cam 10">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="turn 7b"/>
      <attnum name="to right"  val="-15"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="2.5"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="turn 7"/> <!-- included  -->
      <attstr name="fov end"   val="segment line 51a"/> <!-- excluded -->
    </section>

    <section name="cam 11">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="segment line 51b"/>
      <attnum name="to right"  val="-5"/>
      <attnum name="to start"  val="130"/>
      <attnum name="height"    val="4.5"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="segment line 51a"/> <!-- included  -->
      <attstr name="fov end"   val="turn 8"/> <!-- excluded -->
    </section>

    <section name="cam 12">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="turn 9"/>
      <attnum name="to right"  val="-5"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="2.5"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="turn 8"/> <!-- included  -->
      <attstr name="fov end"   val="turn 10-3"/> <!-- excluded -->
    </section>

    <section name="cam 13">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="segment line 5-2"/>
      <attnum name="to right"  val="-5"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="2.5"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="turn 10-3"/> <!-- included  -->
      <attstr name="fov end"   val="turn 10-1"/> <!-- excluded -->
    </section>

    <section name="cam 14">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="turn 10-1-1"/>
      <attnum name="to right"  val="-30"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="2.5"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="turn 10-1"/> <!-- included  -->
      <attstr name="fov end"   val="turn 10-2"/> <!-- excluded -->
    </section>

    <section name="cam 15">
      <!-- Camera's position relative to a segment -->
      <attstr name="segment"   val="turn 10-2"/>
      <attnum name="to right"  val="-5"/>
      <attnum name="to start"  val="0"/>
      <attnum name="height"    val="2.5"/>
      <!-- Camera field of view, indicates the first and last segment viewed -->
      <attstr name="fov start" val="turn 10-2"/> <!-- included  -->
      <attstr name="fov end"   val="last segment"/> <!-- excluded -->
    </section>

  </section>



  <!-- Objects -->
  <section name="Objects">
      &default-objects;
  </section>  <!-- Objects -->

  <section name="Surfaces">
    &default-surfaces;
    <section name="gasphalt">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asphalt.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="100.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>
      <attstr name="raceline name" val="raceline.png"/> 

      <attnum name="friction"           val="1.2"/>
      <attnum name="rolling resistance" val="0.001"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>
      
      <attnum name="roughness" val="0"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>

    <section name="gsand">
      <attnum name="color R1" val="0.3"/>
      <attnum name="color G1" val="0.3"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.4"/>
      <attnum name="color G2" val="0.4"/>
      <attnum name="color B2" val="0.1"/>
      <attstr name="texture name" val="gsand.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="20.0" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>

      <attnum name="friction"           val="0.6"/>
      <attnum name="rolling resistance" val="0.03"/>

      <attstr name="bump name" val="gsandtiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0.03"/>
      <attnum name="roughness wavelength" val="4.0"/>
    </section>

    <section name="g-sand-r">
      <attnum name="color R1" val="0.3"/>
      <attnum name="color G1" val="0.3"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.4"/>
      <attnum name="color G2" val="0.4"/>
      <attnum name="color B2" val="0.1"/>
      <attstr name="texture name" val="asconcr.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="5.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="0.6"/>
      <attnum name="rolling resistance" val="0.03"/>

      <attstr name="bump name" val="gsandtiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0.03"/>
      <attnum name="roughness wavelength" val="4.0"/>
    </section>

      <section name="ggrass">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="grassg1.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attnum name="friction"           val="0.4"/>
	<attnum name="rolling resistance" val="0.01"/>

      <attstr name="bump name" val="gsandtiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="roughness" val="0.05"/>
	<attnum name="roughness wavelength" val="0.5"/>
      </section>

    <section name="gtire-wall">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="gtirewall.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="2.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="1.0"/>
      <attnum name="rebound"            val="0.1"/>
      <attnum name="dammage"            val="1.0"/>
    </section>

    <section name="g-grass3-l">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.4"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.5"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asconcr.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="5" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>

      <attnum name="friction"           val="1.0"/>
      <attnum name="rolling resistance" val="0.005"/>

      <attstr name="bump name" val="grtiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0.01"/>
      <attnum name="roughness wavelength" val="0.2"/>
    </section>

    <section name="g-grass3-r">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.4"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.5"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asconcr.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="5" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>

      <attnum name="friction"           val="1.0"/>
      <attnum name="rolling resistance" val="0.005"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0.01"/>
      <attnum name="roughness wavelength" val="0.2"/>
    </section>

    <section name="g-conc-r">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.4"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.5"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asconcr.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="5" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>

      <attnum name="friction"           val="1.0"/>
      <attnum name="rolling resistance" val="0.005"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0.01"/>
      <attnum name="roughness wavelength" val="0.2"/>
    </section>

    <section name="gconcrete">
      <attnum name="color R1" val="0.3"/>
      <attnum name="color G1" val="0.3"/>
      <attnum name="color B1" val="0.3"/>
      <attnum name="color R2" val="0.4"/>
      <attnum name="color G2" val="0.4"/>
      <attnum name="color B2" val="0.4"/>
      <attstr name="texture name" val="gconcrete.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="15.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="1.0"/>
      <attnum name="rolling resistance" val="0.002"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>

    <section name="as-pits">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asp_n.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attstr name="texture link with previous" val="yes"/>
      <attstr name="texture start on boundary" val="yes"/>
      <attnum name="texture size" val="15.0001" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="1.2"/>
      <attnum name="rolling resistance" val="0.05"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>

    <section name="asphaltl">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asphalt4.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="100.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="1.2"/>
      <attnum name="rolling resistance" val="0.001"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>

    <section name="asphaltr">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asphalt4.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="100.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="1.2"/>
      <attnum name="rolling resistance" val="0.001"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>
    <section name="g-asphalt-r">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asconcr.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="5" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>

      <attnum name="friction"           val="1.2"/>
      <attnum name="rolling resistance" val="0.001"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0.0"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>

    <section name="asb2l">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asb2l.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="100.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="1.2"/>
      <attnum name="rolling resistance" val="0.001"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>
    <section name="asb2r">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asb2r.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="100.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="1.2"/>
      <attnum name="rolling resistance" val="0.001"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>


    <section name="asphalt3">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="asphalt3.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="discrete"/>
      <attnum name="texture size" val="100.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="1.0"/>
      <attnum name="rolling resistance" val="0.001"/>

      <attstr name="bump name" val="astiled.rgb"/>
      <attnum name="bump size" val="2.0" unit="m"/>

      <attnum name="roughness" val="0"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>

    <section name="barrierg1">
      <attnum name="color R1" val="1.0"/>
      <attnum name="color G1" val="0.0"/>
      <attnum name="color B1" val="0.0"/>
      <attnum name="color R2" val="1.0"/>
      <attnum name="color G2" val="1.0"/>
      <attnum name="color B2" val="1.0"/>
      <attstr name="texture name" val="barg1_n.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="10.0" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>

      <attnum name="friction"           val="0.0"/>

      <attnum name="roughness" val="0.03"/>
      <attnum name="roughness wavelength" val="4.0"/>
    </section>

    <section name="barrierg2">
      <attnum name="color R1" val="1.0"/>
      <attnum name="color G1" val="0.0"/>
      <attnum name="color B1" val="0.0"/>
      <attnum name="color R2" val="1.0"/>
      <attnum name="color G2" val="1.0"/>
      <attnum name="color B2" val="1.0"/>
      <attstr name="texture name" val="barg2.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="10.0" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>

      <attnum name="friction"           val="0.0"/>

      <attnum name="roughness" val="0.03"/>
      <attnum name="roughness wavelength" val="4.0"/>
    </section>
    <section name="barrierg3">
      <attnum name="color R1" val="1.0"/>
      <attnum name="color G1" val="0.0"/>
      <attnum name="color B1" val="0.0"/>
      <attnum name="color R2" val="1.0"/>
      <attnum name="color G2" val="1.0"/>
      <attnum name="color B2" val="1.0"/>
      <attstr name="texture name" val="barg3.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="10.0" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>

      <attnum name="friction"           val="0.0"/>

      <attnum name="roughness" val="0.03"/>
      <attnum name="roughness wavelength" val="4.0"/>
    </section>

    <section name="gcurb-5cm-r">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="trcurbr.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="2.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="1.4"/>
      <attnum name="rolling resistance" val="0.0025"/>

      <attnum name="roughness" val="0.05"/>
      <attnum name="roughness wavelength" val="0.3"/>
    </section>

    <section name="gcurb-5cm-l">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.1"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.2"/>
      <attstr name="texture name" val="trcurbl.rgb"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="2.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0" unit="m"/>

      <attnum name="friction"           val="1.4"/>
      <attnum name="rolling resistance" val="0.0025"/>

      <attnum name="roughness" val="0.05"/>
      <attnum name="roughness wavelength" val="0.3"/>
    </section>


  </section>

</params>







