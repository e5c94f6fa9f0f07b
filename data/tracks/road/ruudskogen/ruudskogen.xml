<?xml version="1.0" encoding="UTF-8"?>
<!--
file                : Ruudskogen.xml
auto generated      : by Track Editor
version             : v 0.6.0 24/4/2005
copyright           : (C) 2005 by Charalampos Alexopoulos
email               : 
-->
<!--
This program is free software; you can redistribute it and/or modify it
under the terms of the GNU General Public License as published by
the Free Software Foundation; either version 2 of the License, or
(at your option) any later version.
-->
<!DOCTYPE params SYSTEM "../../../src/libs/tgf/params.dtd" [
<!--  general definitions for tracks  -->
<!ENTITY default-surfaces SYSTEM "../../../data/tracks/surfaces.xml">
]>

<params name="test" type="param" mode="mw">
 <section name="Surfaces">&default-surfaces;
	<section name="rroad">
		<attnum name="color R1" val="0.1"/>
		<attnum name="color G1" val="0.1"/>
		<attnum name="color B1" val="0.1"/>
		<attnum name="color R2" val="0.2"/>
		<attnum name="color G2" val="0.2"/>
		<attnum name="color B2" val="0.2"/>
		<attstr name="texture name" val="road01.png"/>
		<attstr name="texture type" in="discrete, continuous" val="discrete"/>
		<attnum name="texture size" val="35.0" unit="m"/>
		<attnum name="texture mipmap" val="14.0" unit="m"/>
		<attstr name="raceline name" val="raceline.png"/>
		
		<attstr name="bump name" val=""/>
		<attnum name="bump size" val="2.0" unit="m"/>
	
		<attnum name="friction"           val="1.15"/>
		<attnum name="rolling resistance" val="0.001"/>
	
		<attnum name="roughness" val="0.0"/>
		<attnum name="roughness wavelength" val="1.0"/>
 	</section>
	<section name="rroad-pitlines">
		<attnum name="color R1" val="0.1"/>
		<attnum name="color G1" val="0.1"/>
		<attnum name="color B1" val="0.1"/>
		<attnum name="color R2" val="0.2"/>
		<attnum name="color G2" val="0.2"/>
		<attnum name="color B2" val="0.2"/>
		<attstr name="texture name" val="road01-dashlines.png"/>
		<attstr name="texture type" in="discrete, continuous" val="discrete"/>
		<attnum name="texture size" val="35.0" unit="m"/>
		<attnum name="texture mipmap" val="14.0" unit="m"/>
		<attstr name="raceline name" val="raceline.png"/>
	
		<attstr name="bump name" val=""/>
		<attnum name="bump size" val="2.0" unit="m"/>
	
		<attnum name="friction"           val="1.15"/>
		<attnum name="rolling resistance" val="0.001"/>
	
		<attnum name="roughness" val="0.0"/>
		<attnum name="roughness wavelength" val="1.0"/>
 	</section>
	<section name="rroad-pits">
		<attnum name="color R1" val="0.1"/>
		<attnum name="color G1" val="0.1"/>
		<attnum name="color B1" val="0.1"/>
		<attnum name="color R2" val="0.2"/>
		<attnum name="color G2" val="0.2"/>
		<attnum name="color B2" val="0.2"/>
		<attstr name="texture name" val="road01-pits_n.png"/>
		<attstr name="texture type" in="discrete, continuous" val="discrete"/>
		<attnum name="texture size" val="12.0" unit="m"/>
		<attnum name="texture mipmap" val="14.0" unit="m"/>
	
		<attstr name="bump name" val=""/>
		<attnum name="bump size" val="2.0" unit="m"/>
	
		<attnum name="friction"           val="1.15"/>
		<attnum name="rolling resistance" val="0.001"/>
	
		<attnum name="roughness" val="0.0"/>
		<attnum name="roughness wavelength" val="1.0"/>
 	</section>
	<section name="rroad-pitentry">
		<attnum name="color R1" val="0.1"/>
		<attnum name="color G1" val="0.1"/>
		<attnum name="color B1" val="0.1"/>
		<attnum name="color R2" val="0.2"/>
		<attnum name="color G2" val="0.2"/>
		<attnum name="color B2" val="0.2"/>
		<attstr name="texture name" val="road01-pitentry.png"/>
		<attstr name="texture type" in="discrete, continuous" val="discrete"/>
		<attnum name="texture size" val="35.0" unit="m"/>
		<attnum name="texture mipmap" val="14.0" unit="m"/>
		<attstr name="raceline name" val="raceline.png"/>
	
		<attstr name="bump name" val=""/>
		<attnum name="bump size" val="2.0" unit="m"/>
	
		<attnum name="friction"           val="1.15"/>
		<attnum name="rolling resistance" val="0.001"/>
	
		<attnum name="roughness" val="0.0"/>
		<attnum name="roughness wavelength" val="1.0"/>
 	</section>
	<section name="rroad-pitedge">
		<attnum name="color R1" val="0.1"/>
		<attnum name="color G1" val="0.1"/>
		<attnum name="color B1" val="0.1"/>
		<attnum name="color R2" val="0.2"/>
		<attnum name="color G2" val="0.2"/>
		<attnum name="color B2" val="0.2"/>
		<attstr name="texture name" val="road-pitlines.png"/>
		<attstr name="texture type" in="discrete, continuous" val="discrete"/>
		<attnum name="texture size" val="8.0" unit="m"/>
		<attnum name="texture mipmap" val="14.0" unit="m"/>
	
		<attstr name="bump name" val=""/>
		<attnum name="bump size" val="2.0" unit="m"/>
	
		<attnum name="friction"           val="1.15"/>
		<attnum name="rolling resistance" val="0.001"/>
	
		<attnum name="roughness" val="0.0"/>
		<attnum name="roughness wavelength" val="1.0"/>
 	</section>
	<section name="rroad-edge">
		<attnum name="color R1" val="0.1"/>
		<attnum name="color G1" val="0.1"/>
		<attnum name="color B1" val="0.1"/>
		<attnum name="color R2" val="0.2"/>
		<attnum name="color G2" val="0.2"/>
		<attnum name="color B2" val="0.2"/>
		<attstr name="texture name" val="road-edge.png"/>
		<attstr name="texture type" in="discrete, continuous" val="discrete"/>
		<attnum name="texture size" val="35.0" unit="m"/>
		<attnum name="texture mipmap" val="14.0" unit="m"/>
	
		<attstr name="bump name" val=""/>
		<attnum name="bump size" val="2.0" unit="m"/>
	
		<attnum name="friction"           val="1.15"/>
		<attnum name="rolling resistance" val="0.001"/>
	
		<attnum name="roughness" val="0.0"/>
		<attnum name="roughness wavelength" val="1.0"/>
 	</section>
	<section name="rroad-grass">
		<attnum name="color R1" val="0.1"/>
		<attnum name="color G1" val="0.1"/>
		<attnum name="color B1" val="0.1"/>
		<attnum name="color R2" val="0.2"/>
		<attnum name="color G2" val="0.2"/>
		<attnum name="color B2" val="0.2"/>
		<attstr name="texture name" val="road02.png"/>
		<attstr name="texture type" in="discrete, continuous" val="discrete"/>
		<attnum name="texture size" val="20.0" unit="m"/>
		<attnum name="texture mipmap" val="94.0" unit="m"/>
	
		<attstr name="bump name" val=""/>
		<attnum name="bump size" val="2.0" unit="m"/>
	
		<attnum name="friction"           val="0.85"/>
		<attnum name="rolling resistance" val="0.002"/>
	
		<attnum name="roughness" val="0.02"/>
		<attnum name="roughness wavelength" val="1.0"/>
 	</section>
  <section name="rcurb-r">
    <attnum name="color R1" val="0.1"/>
    <attnum name="color G1" val="0.1"/>
    <attnum name="color B1" val="0.1"/>
    <attnum name="color R2" val="0.2"/>
    <attnum name="color G2" val="0.2"/>
    <attnum name="color B2" val="0.2"/>
    <attstr name="texture name" val="road03.png"/>
    <attstr name="texture type" in="discrete, continuous" val="continuous"/>
    <attnum name="texture size" val="8.0" unit="m"/>
    <attnum name="texture mipmap" val="14.0" unit="m"/>
    
    <attstr name="bump name" val=""/>
    <attnum name="bump size" val="2.0" unit="m"/>

    <attnum name="friction"           val="1.2"/>
    <attnum name="rolling resistance" val="0.0025"/>
    
    <attnum name="roughness" val="0.05"/>
    <attnum name="roughness wavelength" val="0.3"/>
  </section>
  <section name="rcurb-l">
    <attnum name="color R1" val="0.1"/>
    <attnum name="color G1" val="0.1"/>
    <attnum name="color B1" val="0.1"/>
    <attnum name="color R2" val="0.2"/>
    <attnum name="color G2" val="0.2"/>
    <attnum name="color B2" val="0.2"/>
    <attstr name="texture name" val="road03.png"/>
    <attstr name="texture type" in="discrete, continuous" val="continuous"/>
    <attnum name="texture size" val="8.0" unit="m"/>
    <attnum name="texture mipmap" val="14.0" unit="m"/>

    <attstr name="bump name" val=""/>
    <attnum name="bump size" val="2.0" unit="m"/>

    <attnum name="friction"           val="1.2"/>
    <attnum name="rolling resistance" val="0.0025"/>

    <attnum name="roughness" val="0.05"/>
    <attnum name="roughness wavelength" val="0.3"/>
  </section>
  <section name="rgrass">
    <attnum name="color R1" val="0.1"/>
    <attnum name="color G1" val="0.4"/>
    <attnum name="color B1" val="0.1"/>
    <attnum name="color R2" val="0.2"/>
    <attnum name="color G2" val="0.5"/>
    <attnum name="color B2" val="0.2"/>
    <attstr name="texture name" val="grass01.png"/>
    <attstr name="texture type" in="discrete, continuous" val="discrete"/>
    <attnum name="texture size" val="16.0" unit="m"/>
    <attnum name="texture mipmap" val="14.0"/>

    <attstr name="bump name" val=""/>
    <attnum name="bump size" val="2.0" unit="m"/>

    <attnum name="friction"           val="0.5"/>
    <attnum name="rolling resistance" val="0.01"/>

    <attnum name="roughness" val="0.05"/>
    <attnum name="roughness wavelength" val="0.5"/>
  </section>
  <section name="rsand">
    <attnum name="color R1" val="0.3"/>
    <attnum name="color G1" val="0.3"/>
    <attnum name="color B1" val="0.1"/>
    <attnum name="color R2" val="0.4"/>
    <attnum name="color G2" val="0.4"/>
    <attnum name="color B2" val="0.1"/>
    <attstr name="texture name" val="sand01.png"/>
    <attstr name="texture type" in="discrete, continuous" val="continuous"/>
    <attnum name="texture size" val="20.0" unit="m"/>
    <attnum name="texture mipmap" val="14.0"/>

    <attstr name="bump name" val=""/>
    <attnum name="bump size" val="2.0" unit="m"/>

    <attnum name="friction"           val="0.5"/>
    <attnum name="rolling resistance" val="0.1"/>

    <attnum name="roughness" val="0.03"/>
    <attnum name="roughness wavelength" val="4.4"/>
  </section>
  <section name="rbarrier">
    <attnum name="color R1" val="0.1"/>
    <attnum name="color G1" val="0.4"/>
    <attnum name="color B1" val="0.1"/>
    <attnum name="color R2" val="0.2"/>
    <attnum name="color G2" val="0.5"/>
    <attnum name="color B2" val="0.2"/>
    <attstr name="texture name" val="auto01_n.png"/>
    <attstr name="texture type" in="discrete, continuous" val="continuous"/>
    <attnum name="texture size" val="30.0" unit="m"/>
    <attnum name="texture mipmap" val="14.0"/>

    <attstr name="bump name" val=""/>
    <attnum name="bump size" val="2.0" unit="m"/>

    <attnum name="friction"           val="0.0"/>

    <attnum name="roughness" val="0.03"/>
    <attnum name="roughness wavelength" val="4.4"/>
    <attnum name="dammage" val="4.0"/>
  </section>
 </section>
  <section name="Header">
    <attstr name="name" val="Ruudskogen" />
    <attstr name="category" val="road" />
    <attnum name="version" val="4" />
    <attstr name="author" val="A. Sumner" />
	<attstr name="description" val="Original track created by Tor Arne Hustvedt for Racer" />
  </section>
  <section name="Graphic">
    <attstr name="3d description" val="ruudskogen.acc" />
		<attstr name="background image" val="background.png"/>
    <attnum name="background color R" val="0.53"/>
    <attnum name="background color G" val="0.58"/>
    <attnum name="background color B" val="0.63"/>

    <attnum name="ambient color R" val="0.1"/>
    <attnum name="ambient color G" val="0.1"/>
    <attnum name="ambient color B" val="0.05"/>

    <attnum name="diffuse color R" val="1"/>
    <attnum name="diffuse color G" val="1"/>
    <attnum name="diffuse color B" val="1"/>

    <attnum name="specular color R" val="0.1"/>
    <attnum name="specular color G" val="0.1"/>
    <attnum name="specular color B" val="0.1"/>

    <attnum name="light position x" val="2500"/>
    <attnum name="light position y" val="2500"/>
    <attnum name="light position z" val="1500"/>

		<attnum name="fov factor" val="0.8"/>
    <section name="Environment Mapping">
      <section name="1">
      	<attstr name="env map image" val="env.png"/>
      </section>
    </section>
    <section name="Terrain Generation">
      <attnum name="track step" unit="m" val="20" />
      <attnum name="border margin" unit="m" val="400" />
      <attnum name="border step" unit="m" val="80" />
      <attnum name="border height" unit="m" val="15" />
      <attstr name="orientation" val="clockwise" />
    </section>
  </section>
  <section name="Main Track">
    <attnum name="width" unit="m" val="11.0" />
    <attnum name="profil steps length" unit="m" val="4.0" />
    <attstr name="surface" val="rroad" />
	<attnum name="raceline widthscale" val="1.5"/>
    <!--Left part of track-->
    <section name="Left Side">
      <attnum name="start width" unit="m" val="4.0" />
      <attnum name="end width" unit="m" val="4.0" />
      <attstr name="surface" val="rgrass" />
    </section>
    <section name="Left Border">
      <attnum name="width" unit="m" val="1.1" />
      <attnum name="height" unit="m" val="0.0" />
      <attstr name="surface" val="rroad-edge" />
      <attstr name="style" val="plan" />
    </section>
    <section name="Left Barrier">
      <attnum name="width" unit="m" val="0.0" />
      <attnum name="height" unit="m" val="1.0" />
      <attstr name="surface" val="rbarrier" />
      <attstr name="style" val="wall" />
    </section>
    <!--End of left part-->
    <!--Right part of track-->
    <section name="Right Side">
      <attnum name="start width" unit="m" val="4.0" />
      <attnum name="end width" unit="m" val="4.0" />
      <attstr name="surface" val="rgrass" />
    </section>
    <section name="Right Border">
      <attnum name="width" unit="m" val="1.1" />
      <attnum name="height" unit="m" val="0.0" />
      <attstr name="surface" val="rroad-grass" />
      <attstr name="style" val="plan" />
    </section>
    <section name="Right Barrier">
      <attnum name="width" unit="m" val="0.0" />
      <attnum name="height" unit="m" val="1.0" />
      <attstr name="surface" val="rbarrier" />
      <attstr name="style" val="wall" />
    </section>
    <!--End of right part-->
    <section name="Pits">
      <attstr name="side" val="left" />
      <attstr name="entry" val="pit entry" />
      <attstr name="start" val="pit start" />
      <attstr name="end" val="pit end" />
      <attstr name="exit" val="pit exit" />
      <attnum name="length" unit="m" val="12.0" />
      <attnum name="width" unit="m" val="5.0" />
    </section>
    <section name="Track Segments">
      <!--******************************-->
      <!--     Segment 1                -->
      <!--******************************-->
      <section name="pit end">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="120.0" />
        <attnum name="z start" unit="m" val="-20" />
        <attnum name="grade" unit="%" val="-0.5" />
        <attnum name="profil end tangent" val="-0.5" unit="%"/>
        <attnum name="profil steps length" unit="m" val="10.0" />
        <attnum name="banking start" unit="deg" val="0.0" />
        <attstr name="surface" val="rroad-pitlines" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="15.0" />
          <attnum name="end width" unit="m" val="15.0" />
          <attstr name="surface" val="rroad-pits" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 2                -->
      <!--******************************-->
      <section name="pit exit">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="5.0" />
        <attnum name="radius" unit="m" val="750.0" />
        <attnum name="end radius" unit="m" val="750.0" />
        <attnum name="grade" unit="%" val="-2" />
        <attnum name="profil end tangent" val="-2" unit="%"/>
        <attnum name="banking end" unit="deg" val="-4.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="15.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rroad-pitentry" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <section name="curve 1">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="5.0" />
        <attnum name="radius" unit="m" val="850.0" />
        <attnum name="end radius" unit="m" val="850.0" />
        <attnum name="grade" unit="%" val="2" />
        <attnum name="profil end tangent" val="2" unit="%"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="4.0" />
          <attstr name="surface" val="rroad-pitentry" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 3                -->
      <!--******************************-->
      <!--******************************-->
      <!--     Segment 4                -->
      <!--******************************-->
      <section name="curve 37">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="90.0" />
        <attnum name="radius" unit="m" val="50.0" />
        <attnum name="end radius" unit="m" val="40.0" />
        <attnum name="grade" unit="%" val="8" />
        <attnum name="profil end tangent" val="-4" unit="%"/>
        <attnum name="banking start" unit="deg" val="-4.0" />
        <attnum name="banking end" unit="deg" val="-7.0" />
        <attstr name="surface" val="rroad" />
    	<attnum name="profil steps length" unit="m" val="4.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="4.0" />
          <attnum name="end width" unit="m" val="4.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
					<attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="18.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 5                -->
      <!--******************************-->
      <section name="curve 5">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="90.0" />
        <attnum name="radius" unit="m" val="37.0" />
        <attnum name="end radius" unit="m" val="40.0" />
        <attnum name="grade" unit="%" val="-6" />
        <attnum name="profil end tangent" val="-6" unit="%"/>
        <attnum name="banking start" unit="deg" val="-7.0" />
        <attnum name="banking end" unit="deg" val="-1.0" />
		<attnum name="profil start tangent" val="-4" unit="%"/>
		<attnum name="profil end tangent" val="4" unit="%"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="4.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="18.0" />
          <attnum name="end width" unit="m" val="16.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 6                -->
      <!--******************************-->
      <section name="curve 6">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="30.0" />
        <attnum name="radius" unit="m" val="270.0" />
        <attnum name="end radius" unit="m" val="90.0" />
        <attnum name="grade" unit="%" val="6" />
        <attnum name="profil end tangent" val="6" unit="%"/>
        <attnum name="banking start" unit="deg" val="-1.0" />
        <attnum name="banking end" unit="deg" val="9.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="14.0" />
          <attnum name="end width" unit="m" val="14.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-r" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="16.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <section name="curve 6b">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="60.0" />
        <attnum name="radius" unit="m" val="45.0" />
        <attnum name="end radius" unit="m" val="45.0" />
        <attnum name="grade" unit="%" val="6" />
        <attnum name="profil end tangent" val="6" unit="%"/>
        <attnum name="banking start" unit="deg" val="9.0" />
        <attnum name="banking end" unit="deg" val="5.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="14.0" />
          <attnum name="end width" unit="m" val="14.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-r" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 8                -->
      <!--******************************-->
      <section name="straight 4">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="25.0" />
        <attnum name="grade" unit="%" val="6" />
        <attnum name="profil end tangent" val="6" unit="%"/>
        <attnum name="banking start" unit="deg" val="5.0" />
        <attnum name="banking end" unit="deg" val="5.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="14.0" />
          <attnum name="end width" unit="m" val="14.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
					<attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 9                -->
      <!--******************************-->
      <section name="curve 8">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="70.0" />
        <attnum name="radius" unit="m" val="45.0" />
        <attnum name="end radius" unit="m" val="90.0" />
        <attnum name="grade" unit="%" val="3" />
        <attnum name="profil end tangent" val="3" unit="%"/>
        <attnum name="banking start" unit="deg" val="5.0" />
        <attnum name="banking end" unit="deg" val="6.0" />
		    <attnum name="profil end tangent" val="-3" unit="%"/>
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="14.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-r" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 10                -->
      <!--******************************-->
      <section name="curve 10">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="20.0" />
        <attnum name="radius" unit="m" val="190.0" />
        <attnum name="end radius" unit="m" val="340.0" />
        <attnum name="grade" unit="%" val="-1" />
        <attnum name="profil end tangent" val="-1" unit="%"/>
        <attnum name="banking start" unit="deg" val="6.0" />
        <attnum name="banking end" unit="deg" val="1.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 11                -->
      <!--******************************-->
      <section name="straight 6">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="43.5" />
        <attnum name="grade" unit="%" val="-1" />
        <attnum name="profil end tangent" val="-1" unit="%"/>
        <attnum name="banking start" unit="deg" val="1.0" />
        <attnum name="banking end" unit="deg" val="0.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="7.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 12                -->
      <!--******************************-->
      <section name="curve 11">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="7.0" />
        <attnum name="radius" unit="m" val="750.0" />
        <attnum name="end radius" unit="m" val="700.0" />
        <attnum name="grade" unit="%" val="-2" />
        <attnum name="profil end tangent" val="-2" unit="%"/>
        <attnum name="banking end" unit="deg" val="0.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="7.0" />
          <attnum name="end width" unit="m" val="4.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <section name="straight 6b">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="100.0" />
        <attnum name="grade" unit="%" val="-2" />
        <attnum name="profil end tangent" val="-2" unit="%"/>
        <attnum name="banking start" unit="deg" val="0.0" />
        <attnum name="banking end" unit="deg" val="0.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="4.0" />
          <attnum name="end width" unit="m" val="4.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <section name="straight 6c">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="60.0" />
        <attnum name="grade" unit="%" val="-2" />
        <attnum name="profil end tangent" val="1" unit="%"/>
        <attnum name="banking start" unit="deg" val="0.0" />
        <attnum name="banking end" unit="deg" val="3.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="4.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 14                -->
      <!--******************************-->
      <section name="curve 12">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="10.0" />
        <attnum name="radius" unit="m" val="150.0" />
        <attnum name="grade" unit="%" val="0" />
        <attnum name="profil end tangent" val="1" unit="%"/>
    	<attnum name="profil steps length" unit="m" val="4.0" />
        <attnum name="banking start" unit="deg" val="3.0" />
        <attnum name="banking end" unit="deg" val="5.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="9.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 15                -->
      <!--******************************-->
      <section name="curve 13">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="10.0" />
        <attnum name="radius" unit="m" val="250.0" />
        <attnum name="end radius" unit="m" val="150.0" />
        <attnum name="grade" unit="%" val="4" />
        <attnum name="profil end tangent" val="4" unit="%"/>
        <attnum name="banking start" unit="deg" val="5.0" />
        <attnum name="banking end" unit="deg" val="3.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-r" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="9.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 16                -->
      <!--******************************-->
      <section name="curve 14">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="35.0" />
        <attnum name="radius" unit="m" val="70.0" />
        <attnum name="end radius" unit="m" val="100.0" />
        <attnum name="banking start" unit="deg" val="3.0" />
        <attnum name="banking end" unit="deg" val="2.0" />
        <attnum name="grade" unit="%" val="2" />
        <attnum name="profil end tangent" val="2" unit="%"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="9.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 17                -->
      <!--******************************-->
      <section name="curve 15">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="20.0" />
        <attnum name="radius" unit="m" val="130.0" />
        <attnum name="end radius" unit="m" val="160.0" />
        <attnum name="grade" unit="%" val="-2" />
        <attnum name="profil end tangent" val="-2" unit="%"/>
        <attnum name="banking start" unit="deg" val="2.0" />
        <attnum name="banking end" unit="deg" val="1.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="9.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 18                -->
      <!--******************************-->
      <section name="curve 16">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="26.0" />
        <attnum name="radius" unit="m" val="120.0" />
        <attnum name="end radius" unit="m" val="166.0" />
        <attnum name="banking start" unit="deg" val="1.0" />
        <attnum name="banking end" unit="deg" val="-2.0" />
        <attnum name="grade" unit="%" val="-5" />
        <attnum name="profil end tangent" val="-5" unit="%"/>
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 20                -->
      <!--******************************-->
      <section name="straight 10">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="20.0" />
        <attnum name="grade" unit="%" val="-5" />
        <attnum name="profil end tangent" val="-5" unit="%"/>
        <attnum name="banking start" unit="deg" val="-2.0" />
        <attnum name="banking end" unit="deg" val="0.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 21                -->
      <!--******************************-->
      <section name="curve 17">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="20.0" />
        <attnum name="radius" unit="m" val="320.0" />
        <attnum name="end radius" unit="m" val="200.0" />
        <attnum name="grade" unit="%" val="-5" />
        <attnum name="profil end tangent" val="-5" unit="%"/>
        <attnum name="banking start" unit="deg" val="0.0" />
        <attnum name="banking end" unit="deg" val="2.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-r" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 23                -->
      <!--******************************-->
      <section name="curve 18">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="14.999999999999998" />
        <attnum name="radius" unit="m" val="350.0" />
        <attnum name="end radius" unit="m" val="450.0" />
        <attnum name="grade" unit="%" val="-2" />
        <attnum name="profil end tangent" val="-2" unit="%"/>
        <attnum name="banking start" unit="deg" val="2.0" />
        <attnum name="banking end" unit="deg" val="1.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <section name="curve 18b">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="14.999999999999998" />
        <attnum name="radius" unit="m" val="110.0" />
        <attnum name="grade" unit="%" val="-1" />
        <attnum name="profil end tangent" val="-1" unit="%"/>
        <attnum name="banking start" unit="deg" val="1.0" />
        <attnum name="banking end" unit="deg" val="4.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
					<attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 25                -->
      <!--******************************-->
      <section name="curve 19">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="45.0" />
        <attnum name="radius" unit="m" val="90.0" />
        <attnum name="grade" unit="%" val="1" />
        <attnum name="profil end tangent" val="1" unit="%"/>
        <attnum name="banking start" unit="deg" val="4.0" />
        <attnum name="banking end" unit="deg" val="9.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="16.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-r" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="4.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 26                -->
      <!--******************************-->
      <section name="curve 20">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="20.0" />
        <attnum name="radius" unit="m" val="70.0" />
        <attnum name="end radius" unit="m" val="110.0" />
        <attnum name="grade" unit="%" val="2" />
        <attnum name="profil end tangent" val="2" unit="%"/>
        <attnum name="banking start" unit="deg" val="9.0" />
        <attnum name="banking end" unit="deg" val="10.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="16.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="4.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 27                -->
      <!--******************************-->
      <section name="curve 21">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="8.0" />
        <attnum name="radius" unit="m" val="250.0" />
        <attnum name="end radius" unit="m" val="250.0" />
        <attnum name="grade" unit="%" val="3" />
        <attnum name="profil end tangent" val="3" unit="%"/>
        <attnum name="banking start" unit="deg" val="10.0" />
        <attnum name="banking end" unit="deg" val="2.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
					<attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 28                -->
      <!--******************************-->
      <section name="straight 14">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="60.0" />
    	<attnum name="profil steps length" unit="m" val="6.0" />
        <attnum name="grade" unit="%" val="4" />
				<attnum name="profil end tangent" val="4" unit="%"/>
        <attnum name="banking start" unit="deg" val="2.0" />
        <attnum name="banking end" unit="deg" val="0.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 29                -->
      <!--******************************-->
      <section name="curve 22">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="3.0" />
        <attnum name="radius" unit="m" val="950.0" />
        <attnum name="end radius" unit="m" val="750.0" />
    	<attnum name="profil steps length" unit="m" val="4.0" />
        <attnum name="grade" unit="%" val="4" />
				<attnum name="profil end tangent" val="4" unit="%"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 30                -->
      <!--******************************-->
      <section name="straight 15">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="80.0" />
		    <attnum name="grade" unit="%" val="3" />
		    <attnum name="profil end tangent" val="3" unit="%"/>
    	  <attnum name="profil steps length" unit="m" val="8.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 31                -->
      <!--******************************-->
      <section name="curve 23">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="2.0" />
        <attnum name="radius" unit="m" val="850.0" />
        <attnum name="end radius" unit="m" val="750.0" />
		    <attnum name="grade" unit="%" val="1.5" />
				<attnum name="profil steps length" unit="m" val="4.0" />
		    <attnum name="profil end tangent" val="1.5" unit="%"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 32                -->
      <!--******************************-->
      <section name="straight 16">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="50.0" />
		    <attnum name="grade" unit="%" val="0.7" />
		    <attnum name="profil end tangent" val="0.7" unit="%"/>
    	  <attnum name="profil steps length" unit="m" val="5.0" />
        <attnum name="banking start" unit="deg" val="0.0" />
        <attnum name="banking end" unit="deg" val="-6.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-r" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="16.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 33                -->
      <!--******************************-->
      <section name="curve 24">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="90.0" />
        <attnum name="radius" unit="m" val="50.0" />
        <attnum name="end radius" unit="m" val="75.0" />
    	  <attnum name="profil steps length" unit="m" val="4.0" />
		    <attnum name="grade" unit="%" val="-10" />
		    <attnum name="profil end tangent" val="-10" unit="%"/>
        <attnum name="banking start" unit="deg" val="-6.0" />
        <attnum name="banking end" unit="deg" val="-1.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
					<attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="16.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 34                -->
      <!--******************************-->
      <section name="straight 17">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="15.0" />
		    <attnum name="grade" unit="%" val="-10" />
		    <attnum name="profil end tangent" val="-10" unit="%"/>
        <attnum name="banking start" unit="deg" val="-1.0" />
        <attnum name="banking end" unit="deg" val="1.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="12.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 35                -->
      <!--******************************-->
      <section name="curve 25">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="80.0" />
        <attnum name="radius" unit="m" val="75.0" />
        <attnum name="end radius" unit="m" val="65.0" />
		    <attnum name="grade" unit="%" val="-9" />
		    <attnum name="profil end tangent" val="-9" unit="%"/>
        <attnum name="banking start" unit="deg" val="1.0" />
        <attnum name="banking end" unit="deg" val="11.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="16.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-r" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="12.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 36                -->
      <!--******************************-->
      <section name="curve 26">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="20.0" />
        <attnum name="radius" unit="m" val="100.0" />
        <attnum name="end radius" unit="m" val="130.0" />
		    <attnum name="grade" unit="%" val="-8" />
		    <attnum name="profil end tangent" val="-8" unit="%"/>
        <attnum name="banking start" unit="deg" val="11.0" />
        <attnum name="banking end" unit="deg" val="9.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="16.0" />
          <attnum name="end width" unit="m" val="10.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 37                -->
      <!--******************************-->
      <section name="curve 27">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="10.0" />
        <attnum name="radius" unit="m" val="200.0" />
        <attnum name="end radius" unit="m" val="300.0" />
		    <attnum name="grade" unit="%" val="1" />
		    <attnum name="profil end tangent" val="1" unit="%"/>
        <attnum name="banking start" unit="deg" val="9.0" />
        <attnum name="banking end" unit="deg" val="4.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="10.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
					<attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 38                -->
      <!--******************************-->
      <section name="straight 18">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="160.0" />
		    <attnum name="grade" unit="%" val="12" />
		    <attnum name="profil end tangent" val="6" unit="%"/>
    		<attnum name="profil steps length" unit="m" val="7.0" />
        <attnum name="banking start" unit="deg" val="3.0" />
        <attnum name="banking end" unit="deg" val="0.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 40                -->
      <!--******************************-->
      <section name="curve 28">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="6.0" />
        <attnum name="radius" unit="m" val="450.0" />
		    <attnum name="grade" unit="%" val="2" />
		    <attnum name="profil end tangent" val="-2" unit="%"/>
    	  <attnum name="profil steps length" unit="m" val="4.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 41                -->
      <!--******************************-->
      <section name="straight 20">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="40.0" />
		    <attnum name="grade" unit="%" val="-4" />
		    <attnum name="profil end tangent" val="-4" unit="%"/>
    	<attnum name="profil steps length" unit="m" val="5.0" />
        <attnum name="banking end" unit="deg" val="2.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 42                -->
      <!--******************************-->
      <section name="curve 29">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="6.0" />
        <attnum name="radius" unit="m" val="950.0" />
        <attnum name="end radius" unit="m" val="350.0" />
    	<attnum name="profil steps length" unit="m" val="4.0" />
		    <attnum name="grade" unit="%" val="-7" />
		    <attnum name="profil end tangent" val="-7" unit="%"/>
        <attnum name="banking start" unit="deg" val="2.0" />
        <attnum name="banking end" unit="deg" val="5.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 43                -->
      <!--******************************-->
      <section name="straight 21">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="40.0" />
        <attnum name="grade" unit="%" val="-7" />
		    <attnum name="profil end tangent" val="-7" unit="%"/>
    	<attnum name="profil steps length" unit="m" val="5.0" />
        <attnum name="banking start" unit="deg" val="5.0" />
        <attnum name="banking end" unit="deg" val="7.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="8.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 44                -->
      <!--******************************-->
      <section name="curve 30">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="20.0" />
        <attnum name="radius" unit="m" val="320.0" />
        <attnum name="end radius" unit="m" val="200.0" />
        <attnum name="grade" unit="%" val="-2" />
		    <attnum name="profil end tangent" val="2" unit="%"/>
    	  <attnum name="profil steps length" unit="m" val="4.0" />
        <attnum name="banking start" unit="deg" val="7.0" />
        <attnum name="banking end" unit="deg" val="8.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="11.0" />
          <attnum name="end width" unit="m" val="15.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="8.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <section name="curve 30b">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="22.0" />
        <attnum name="radius" unit="m" val="170.0" />
        <attnum name="end radius" unit="m" val="80.0" />
        <attnum name="grade" unit="%" val="1" />
		    <attnum name="profil end tangent" val="1" unit="%"/>
        <attnum name="banking start" unit="deg" val="8.0" />
        <attnum name="banking end" unit="deg" val="8.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="15.0" />
          <attnum name="end width" unit="m" val="15.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-r" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="4.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 45                -->
      <!--******************************-->
      <section name="curve 31">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="48.0" />
        <attnum name="radius" unit="m" val="110.0" />
        <attnum name="end radius" unit="m" val="220.0" />
        <attnum name="grade" unit="%" val="7" />
		    <attnum name="profil end tangent" val="7" unit="%"/>
        <attnum name="banking start" unit="deg" val="8.0" />
        <attnum name="banking end" unit="deg" val="7.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="15.0" />
          <attnum name="end width" unit="m" val="15.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
					<attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="4.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 46                -->
      <!--******************************-->
      <section name="straight 22">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="60.0" />
    	<attnum name="profil steps length" unit="m" val="6.0" />
        <attnum name="grade" unit="%" val="7" />
		    <attnum name="profil end tangent" val="7" unit="%"/>
        <attnum name="banking start" unit="deg" val="7.0" />
        <attnum name="banking end" unit="deg" val="6.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-l" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="15.0" />
          <attnum name="end width" unit="m" val="15.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 47                -->
      <!--******************************-->
      <section name="curve 32">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="20.0" />
        <attnum name="radius" unit="m" val="300.0" />
        <attnum name="end radius" unit="m" val="240.0" />
        <attnum name="grade" unit="%" val="7" />
		    <attnum name="profil end tangent" val="7" unit="%"/>
        <attnum name="banking start" unit="deg" val="6.0" />
        <attnum name="banking end" unit="deg" val="7.0" />
    	<attnum name="profil steps length" unit="m" val="4.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="15.0" />
          <attnum name="end width" unit="m" val="14.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 49                -->
      <!--******************************-->
      <section name="curve 33">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="30.0" />
        <attnum name="radius" unit="m" val="180.0" />
        <attnum name="end radius" unit="m" val="90.0" />
        <attnum name="grade" unit="%" val="3" />
		    <attnum name="profil end tangent" val="-4" unit="%"/>
        <attnum name="banking start" unit="deg" val="7.0" />
        <attnum name="banking end" unit="deg" val="7.0" />
        <!--Left part of segment-->
        <section name="Left Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="14.0" />
          <attnum name="end width" unit="m" val="14.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.1" />
          <attstr name="surface" val="rcurb-r" />
          <attstr name="style" val="curb" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 51                -->
      <!--******************************-->
      <section name="curve 34">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="20.0" />
        <attnum name="radius" unit="m" val="100.0" />
        <attnum name="end radius" unit="m" val="190.0" />
				<attnum name="grade" unit="%" val="-5"/>
		<attnum name="profil end tangent" val="-5" unit="%"/>
        <attnum name="banking start" unit="deg" val="7.0" />
        <attnum name="banking end" unit="deg" val="5.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="14.0" />
          <attnum name="end width" unit="m" val="14.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 53                -->
      <!--******************************-->
      <section name="curve 39">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="30.0" />
        <attnum name="radius" unit="m" val="257.0" />
        <attnum name="end radius" unit="m" val="114.0" />
				<attnum name="grade" unit="%" val="-9"/>
		    <attnum name="profil end tangent" val="-9" unit="%"/>
        <attnum name="banking start" unit="deg" val="5.0" />
        <attnum name="banking end" unit="deg" val="1.0" />
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="15.0" />
          <attnum name="end width" unit="m" val="15.0" />
          <attstr name="surface" val="rsand" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <section name="pit entry">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="10.0" />
        <attnum name="radius" unit="m" val="336.0" />
        <attnum name="end radius" unit="m" val="318.0" />
				<attnum name="grade" unit="%" val="-8"/>
        <attstr name="surface" val="rroad-pitlines" />
		    <attnum name="profil end tangent" val="-8" unit="%"/>
        <attnum name="banking start" unit="deg" val="1.0" />
        <attnum name="banking end" unit="deg" val="0.0" />
        <!--Left part of segment-->
        <section name="Left Border">
         <attstr name="surface" val="rroad-edge" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Side">
          <attnum name="start width" unit="m" val="15.0" />
          <attnum name="end width" unit="m" val="15.0" />
          <attstr name="surface" val="rroad-pitentry" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Border">
          <attnum name="height" unit="m" val="0.0" />
          <attstr name="surface" val="rroad-grass" />
					<attstr name="style" val="plan" />
        </section>
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 55                -->
      <!--******************************-->
      <section name="pit start">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="72.0" />
				<attnum name="grade" unit="%" val="-3"/>
        <attnum name="z end" unit="m" val="-20" />
    	<attnum name="profil steps length" unit="m" val="10.0" />
    		<attnum name="profil end tangent" val="-1" unit="%"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="15.0" />
          <attnum name="end width" unit="m" val="15.0" />
          <attstr name="surface" val="rroad-pits" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="6.0" />
          <attnum name="end width" unit="m" val="6.0" />
          <attstr name="surface" val="rgrass" />
        </section>
        <!--End of right part-->
      </section>
    </section>
  </section>
  <section name="Cameras">
    <section name="cam 0">
      <attstr name="segment" val="pit start"/>
      <attnum name="to right" val="30"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="7"/>
      <attstr name="fov start" val="curve 39"/>
      <attstr name="fov end" val="curve 37"/>
    </section>  
    <section name="cam 1">
      <attstr name="segment" val="curve 6"/>
      <attnum name="to right" val="-30"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="24"/>
      <attstr name="fov start" val="curve 37"/>
      <attstr name="fov end" val="straight 4"/>
    </section>  
    <section name="cam 2">
      <attstr name="segment" val="curve 10"/>
      <attnum name="to right" val="20"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="10"/>
      <attstr name="fov start" val="straight 4"/>
      <attstr name="fov end" val="straight 6b"/>
    </section>  
    <section name="cam 3">
      <attstr name="segment" val="curve 13"/>
      <attnum name="to right" val="20"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="2"/>
      <attstr name="fov start" val="straight 6b"/>
      <attstr name="fov end" val="curve 16"/>
    </section>  
    <section name="cam 4">
      <attstr name="segment" val="curve 17"/>
      <attnum name="to right" val="-26"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="12"/>
      <attstr name="fov start" val="curve 16"/>
      <attstr name="fov end" val="curve 18"/>
    </section>  
    <section name="cam 5">
      <attstr name="segment" val="curve 19"/>
      <attnum name="to right" val="16"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="12"/>
      <attstr name="fov start" val="curve 18"/>
      <attstr name="fov end" val="straight 14"/>
    </section>  
    <section name="cam 6">
      <attstr name="segment" val="straight 16"/>
      <attnum name="to right" val="-8"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="2"/>
      <attstr name="fov start" val="straight 14"/>
      <attstr name="fov end" val="curve 24"/>
    </section>  
    <section name="cam 7">
      <attstr name="segment" val="curve 26"/>
      <attnum name="to right" val="22"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="2"/>
      <attstr name="fov start" val="curve 24"/>
      <attstr name="fov end" val="curve 28"/>
    </section>  
    <section name="cam 8">
      <attstr name="segment" val="curve 30b"/>
      <attnum name="to right" val="16"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="2"/>
      <attstr name="fov start" val="curve 28"/>
      <attstr name="fov end" val="straight 22"/>
    </section>  
    <section name="cam 9">
      <attstr name="segment" val="curve 34"/>
      <attnum name="to right" val="16"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="8"/>
      <attstr name="fov start" val="straight 22"/>
      <attstr name="fov end" val="curve 39"/>
    </section>  
  </section>  
</params>

