<?xml version="1.0" encoding="UTF-8"?>
<!--
    file                : alpine-2.xml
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
<!ENTITY default-objects SYSTEM "../../../data/tracks/objects.xml">
]>

<params name="test" type="param" mode="mw">
  <section name="Surfaces">
    &default-surfaces;
    <section name="a2-road">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.4"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.5"/>
      <attstr name="texture name" val="road.png"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="30.0" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>
      
      <attstr name="bump name" val=""/>
      <attnum name="bump size" val="2.0" unit="m"/>
      
      <attnum name="friction"           val="1.0"/>
      <attnum name="rolling resistance" val="0.002"/>
      
      <attnum name="roughness" val="0.0"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>
    <section name="a2-road-pits">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.4"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.5"/>
      <attstr name="texture name" val="road-pits.png"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="15.0" unit="m"/>
      <attnum name="texture mipmap" val="0.0"/>
      
      <attstr name="bump name" val=""/>
      <attnum name="bump size" val="2.0" unit="m"/>
      
      <attnum name="friction"           val="1.05"/>
      <attnum name="rolling resistance" val="0.05"/>
      
      <attnum name="roughness" val="0.004"/>
      <attnum name="roughness wavelength" val="1.0"/>
    </section>
    <section name="a2-road-gravel">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.4"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.5"/>
      <attstr name="texture name" val="road-gravel.png"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="30.0" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>
      
      <attstr name="bump name" val=""/>
      <attnum name="bump size" val="2.0" unit="m"/>
      
      <attnum name="friction"           val="0.9"/>
      <attnum name="rolling resistance" val="0.02"/>
      
      <attnum name="roughness" val="0.03"/>
      <attnum name="roughness wavelength" val="3.0"/>
    </section>
    <section name="a2-gravel">
      <attnum name="color R1" val="0.1"/>
      <attnum name="color G1" val="0.1"/>
      <attnum name="color B1" val="0.4"/>
      <attnum name="color R2" val="0.2"/>
      <attnum name="color G2" val="0.2"/>
      <attnum name="color B2" val="0.5"/>
      <attstr name="texture name" val="snow.png"/>
      <attstr name="texture type" in="discrete, continuous" val="continuous"/>
      <attnum name="texture size" val="5.0" unit="m"/>
      <attnum name="texture mipmap" val="4.0"/>
      
      <attstr name="bump name" val=""/>
      <attnum name="bump size" val="2.0" unit="m"/>
      
      <attnum name="friction"           val="0.6"/>
      <attnum name="rolling resistance" val="0.2"/>
      
      <attnum name="roughness" val="0.06"/>
      <attnum name="roughness wavelength" val="4.0"/>
    </section>
  </section>
  <!-- Objects -->
  <section name="Objects">&default-objects;
    <section name="tree_1">
      <attstr name="object" val="tree_1.ac"/>
      <attnum name="color" val="0x00ff10"/>
      <attstr name="orientation type" val="random"/>
    </section>
    <section name="tree_1b">
      <attstr name="object" val="tree_1b.ac"/>
      <attnum name="color" val="0x00ff1b"/>
      <attstr name="orientation type" val="random"/>
    </section>
    <section name="tree_2">
      <attstr name="object" val="tree_2.ac"/>
      <attnum name="color" val="0x00ff20"/>
      <attstr name="orientation type" val="random"/>
    </section>
    <section name="tree_2b">
      <attstr name="object" val="tree_2b.ac"/>
      <attnum name="color" val="0x00ff2b"/>
      <attstr name="orientation type" val="random"/>
    </section>
    <section name="tree_3">
      <attstr name="object" val="tree_3.ac"/>
      <attnum name="color" val="0x00ff30"/>
      <attstr name="orientation type" val="random"/>
    </section>
    <section name="tree_3b">
      <attstr name="object" val="tree_3b.ac"/>
      <attnum name="color" val="0x00ff3b"/>
      <attstr name="orientation type" val="random"/>
    </section>
    <section name="tree_4">
      <attstr name="object" val="tree_4.ac"/>
      <attnum name="color" val="0x00ff40"/>
      <attstr name="orientation type" val="random"/>
    </section>
    <section name="truck_1">
      <attstr name="object" val="truck_1.ac"/>
      <attnum name="color" val="0x00ffa1"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="180" unit="deg"/>
    </section>
    <section name="truck_2">
      <attstr name="object" val="truck_2.ac"/>
      <attnum name="color" val="0x00ffa2"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="180" unit="deg"/>
    </section>
    <section name="truck_3">
      <attstr name="object" val="truck_3.ac"/>
      <attnum name="color" val="0x00ffa3"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="180" unit="deg"/>
    </section>
    <section name="truck_4">
      <attstr name="object" val="truck_4.ac"/>
      <attnum name="color" val="0x00ffa4"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="180" unit="deg"/>
    </section>
    <section name="truck_5">
      <attstr name="object" val="truck_5.ac"/>
      <attnum name="color" val="0x00ffa5"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="180" unit="deg"/>
    </section>
    <section name="truck_6">
      <attstr name="object" val="truck_6.ac"/>
      <attnum name="color" val="0x00ffa6"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="180" unit="deg"/>
    </section>
    <section name="truck_7">
      <attstr name="object" val="truck_7.ac"/>
      <attnum name="color" val="0x00ffa7"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="180" unit="deg"/>
    </section>
    <section name="truck_8">
      <attstr name="object" val="truck_8.ac"/>
      <attnum name="color" val="0x00ffa8"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="180" unit="deg"/>
    </section>
    <section name="truck_9">
      <attstr name="object" val="truck_9.ac"/>
      <attnum name="color" val="0x00ffa9"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="180" unit="deg"/>
    </section>
    <section name="bridge_1">
      <attstr name="object" val="bridge_1.ac"/>
      <attnum name="color" val="0x00ffb1"/>
      <attstr name="orientation type" val="standard"/>
    </section>
    <section name="lake_1">
      <attstr name="object" val="lake_1.ac"/>
      <attnum name="color" val="0x00ffc1"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="-20" unit="deg"/>
    </section>
    <section name="tunnel">
      <attstr name="object" val="tunnel.ac"/>
      <attnum name="color" val="0x00ffd1"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="0" unit="deg"/>
    </section>
    <section name="parking">
      <attstr name="object" val="parking.ac"/>
      <attnum name="color" val="0x00ffe1"/>
      <attstr name="orientation type" val="standard"/>
      <attnum name="orientation" val="0" unit="deg"/>
    </section>
    <section name="forest_1">
      <attstr name="object" val="forest_1.ac"/>
      <attnum name="color" val="0x00fff1"/>
      <attstr name="orientation type" val="random"/>
    </section>
  </section>  <!-- Objects -->
  
  <section name="Header">
    <attstr name="name" val="Alpine 2" />
    <attstr name="category" val="road" />
    <attnum name="version" val="4" />
    <attstr name="author" val="D. Schellhammer" />
    <attstr name="description" val="Slow mountain road" />
  </section>
  
  <section name="Graphic">
    <attstr name="3d description" val="alpine-2.acc" />
    <attstr name="background image" val="background.png"/>
    <attnum name="background type" val="4"/>
    <attnum name="background color R" val="0.82"/>
    <attnum name="background color G" val="0.85"/>
    <attnum name="background color B" val="0.95"/>
    <attnum name="light position x" val="-900"/>
    <attnum name="light position y" val="3220"/>
    <attnum name="light position z" val="1543"/>

    <attnum name="ambient color R" val="0.08"/>
    <attnum name="ambient color G" val="0.08"/>
    <attnum name="ambient color B" val="0.1"/>
    
    <attnum name="diffuse color R" val="1"/>
    <attnum name="diffuse color G" val="1"/>
    <attnum name="diffuse color B" val="1"/>
    
    <attnum name="specular color R" val="0.6"/>
    <attnum name="specular color G" val="0.6"/>
    <attnum name="specular color B" val="0.6"/>
    
    <attnum name="fov factor" val="1.0"/>
    
    <section name="Terrain Generation">
      <attnum name="track step" unit="m" val="20" />
      <attnum name="border margin" unit="m" val="50" />
      <attnum name="border step" unit="m" val="30" />
      <attnum name="border height" unit="m" val="15" />
      <attstr name="orientation" val="counter-clockwise" />
      <attstr name="elevation map" val="elevation-map.png"/>
      <attnum name="maximum altitude" val="100"/>
      <attnum name="minimum altitude" val="0"/>
      <attnum name="group size" val="100"/>
      <attstr name="surface" val="a2-gravel"/>
      <section name="Object Maps">
        <section name="map 1">
          <attstr name="object map" val="object-map1.png"/>
        </section>
      </section>
    </section>
  </section>
  <section name="Main Track">
    <attnum name="width" unit="m" val="10.0" />
    <attnum name="profil steps length" unit="m" val="4.0" />
    <attstr name="surface" val="a2-road" />
    <!--Left part of track-->
    <section name="Left Side">
      <attnum name="start width" unit="m" val="4.0" />
      <attnum name="end width" unit="m" val="4.0" />
      <attstr name="surface" val="a2-gravel" />
    </section>
    <section name="Left Border">
      <attnum name="width" unit="m" val="0.5" />
      <attnum name="height" unit="m" val="0.05" />
      <attstr name="surface" val="a2-road-gravel" />
      <attstr name="style" val="plan" />
    </section>
    <section name="Left Barrier">
      <attnum name="width" unit="m" val="0.0" />
      <attnum name="height" unit="m" val="1.0" />
      <attstr name="surface" val="barrier" />
      <attstr name="style" val="fence" />
    </section>
    <!--End of left part-->
    <!--Right part of track-->
    <section name="Right Side">
      <attnum name="start width" unit="m" val="4.0" />
      <attnum name="end width" unit="m" val="4.0" />
      <attstr name="surface" val="a2-gravel" />
    </section>
    <section name="Right Border">
      <attnum name="width" unit="m" val="0.5" />
      <attnum name="height" unit="m" val="0.05" />
      <attstr name="surface" val="a2-road-gravel" />
      <attstr name="style" val="plan" />
    </section>
    <section name="Right Barrier">
      <attnum name="width" unit="m" val="0.1" />
      <attnum name="height" unit="m" val="1.0" />
      <attstr name="surface" val="barrier" />
      <attstr name="style" val="fence" />
    </section>
    <!--End of right part-->
    <section name="Pits">
      <attstr name="side" val="right" />
      <attstr name="entry" val="straight 37" />
      <attstr name="start" val="straight 38" />
      <attstr name="end" val="straight 1" />
      <attstr name="exit" val="straight 2" />
      <attnum name="length" unit="m" val="15.0" />
      <attnum name="width" unit="m" val="5.0" />
    </section>
    <section name="Track Segments">
      <!--******************************-->
      <!--     Segment 1                -->
      <!--******************************-->
      <section name="straight 1">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="90.0" />
        <attnum name="z start" unit="m" val="0.0" />
        <attnum name="z end" unit="m" val="0.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="2" />
      		<attstr name="surface" val="a2-gravel" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
      		<attstr name="surface" val="a2-road-gravel" />
          <attstr name="style" val="plan"/>
        </section>
        <section name="Left Barrier">
          <attnum name="width" unit="m" val="0.1" />
          <attnum name="height" unit="m" val="0.5" />
          <attstr name="surface" val="barrier" />
          <attstr name="style" val="fence" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="15" />
          <attnum name="end width" unit="m" val="15" />
          <attstr name="surface" val="a2-road-pits" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="surface" val="a2-road" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Right Barrier">
          <attnum name="width" unit="m" val="0.1" />
          <attnum name="height" unit="m" val="0.5" />
          <attstr name="surface" val="barrier" />
          <attstr name="style" val="fence" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 2                -->
      <!--******************************-->
      <section name="straight 2">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="60.0" />
        <attnum name="z start" unit="m" val="0.0" />
        <attnum name="z end" unit="m" val="0.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="15" />
          <attnum name="end width" unit="m" val="2" />
          <attstr name="surface" val="a2-road" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 3                -->
      <!--******************************-->
      <section name="straight 3">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="170.0" />
        <attnum name="z start" unit="m" val="0.0" />
        <attnum name="z end" unit="m" val="5.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="5"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="0.5" />
          <attstr name="surface" val="a2-gravel" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="surface" val="a2-road-gravel" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 4                -->
      <!--******************************-->
      <section name="curve 4">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="40.0" />
        <attnum name="radius" unit="m" val="150.0" />
        <attnum name="z start" unit="m" val="5.0" />
        <attnum name="z end" unit="m" val="10.0" />
        <attnum name="profil start tangent" unit="%" val="5"/>
        <attnum name="profil end tangent" unit="%" val="10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 5                -->
      <!--******************************-->
      <section name="curve 5">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="120" />
        <attnum name="radius" unit="m" val="70.0" />
        <attnum name="z start" unit="m" val="10.0" />
        <attnum name="z end" unit="m" val="35.0" />
        <attnum name="profil start tangent" unit="%" val="10"/>
        <attnum name="profil end tangent" unit="%" val="10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 6                -->
      <!--******************************-->
      <section name="straight 6">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="120.0" />
        <attnum name="z start" unit="m" val="35.0" />
        <attnum name="z end" unit="m" val="45.0" />
        <attnum name="profil start tangent" unit="%" val="10"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 7                -->
      <!--******************************-->
      <section name="curve 7">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="40.0" />
        <attnum name="radius" unit="m" val="100.0" />
        <attnum name="z start" unit="m" val="45.0" />
        <attnum name="z end" unit="m" val="40.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="-7"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 8                -->
      <!--******************************-->
      <section name="curve 8">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="20.0" />
        <attnum name="radius" unit="m" val="100.0" />
        <attnum name="z start" unit="m" val="40.0" />
        <attnum name="z end" unit="m" val="38.0" />
        <attnum name="profil start tangent" unit="%" val="-7"/>
        <attnum name="profil end tangent" unit="%" val="-10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 9                -->
      <!--******************************-->
      <section name="straight 9">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="120.0" />
        <attnum name="z start" unit="m" val="38.0" />
        <attnum name="z end" unit="m" val="30.0" />
        <attnum name="profil start tangent" unit="%" val="-10"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 10                -->
      <!--******************************-->
      <section name="curve 10">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="140.0" />
        <attnum name="radius" unit="m" val="50.0" />
        <attnum name="z start" unit="m" val="30.0" />
        <attnum name="z end" unit="m" val="40.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 11                -->
      <!--******************************-->
      <section name="straight 11">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="220.0" />
        <attnum name="z start" unit="m" val="40.0" />
        <attnum name="z end" unit="m" val="60.0" />
        <attnum name="profil start tangent" unit="%" val="10"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 12                -->
      <!--******************************-->
      <section name="curve 12">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="180.0" />
        <attnum name="radius" unit="m" val="40.0" />
        <attnum name="z start" unit="m" val="60.0" />
        <attnum name="z end" unit="m" val="45.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="-10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 13                -->
      <!--******************************-->
      <section name="straight 13">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="150.0" />
        <attnum name="z start" unit="m" val="45.0" />
        <attnum name="z end" unit="m" val="30.0" />
        <attnum name="profil start tangent" unit="%" val="-10"/>
        <attnum name="profil end tangent" unit="%" val="-5"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 14                -->
      <!--******************************-->
      <section name="curve 14">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="90.0" />
        <attnum name="radius" unit="m" val="50.0" />
        <attnum name="z start" unit="m" val="30.0" />
        <attnum name="z end" unit="m" val="25.0" />
        <attnum name="profil start tangent" unit="%" val="-5"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 15                -->
      <!--******************************-->
      <section name="straight 15">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="120.0" />
        <attnum name="z start" unit="m" val="25.0" />
        <attnum name="z end" unit="m" val="30.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 16                -->
      <!--******************************-->
      <section name="curve 16">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="90.0" />
        <attnum name="radius" unit="m" val="50.0" />
        <attnum name="z start" unit="m" val="30.0" />
        <attnum name="z end" unit="m" val="35.0" />
        <attnum name="profil start tangent" unit="%" val="10"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 17                -->
      <!--******************************-->
      <section name="straight 17">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="65.0" />
        <attnum name="z start" unit="m" val="35.0" />
        <attnum name="z end" unit="m" val="35.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Barrier">
          <attnum name="width" unit="m" val="0.3" />
          <attnum name="height" unit="m" val="0.5" />
          <attstr name="surface" val="wall2" />
          <attstr name="style" val="curb" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Right Barrier">
          <attnum name="width" unit="m" val="0.3" />
          <attnum name="height" unit="m" val="0.5" />
          <attstr name="surface" val="wall2" />
          <attstr name="style" val="curb" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 18                -->
      <!--******************************-->
      <section name="straight 18">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="35.0" />
        <attnum name="z start" unit="m" val="35.0" />
        <attnum name="z end" unit="m" val="37.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Barrier">
          <attnum name="width" unit="m" val="0.1" />
          <attnum name="height" unit="m" val="0.5" />
          <attstr name="surface" val="barrier" />
          <attstr name="style" val="fence" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Right Barrier">
          <attnum name="width" unit="m" val="0.1" />
          <attnum name="height" unit="m" val="0.5" />
          <attstr name="surface" val="barrier" />
          <attstr name="style" val="fence" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 19                -->
      <!--******************************-->
      <section name="curve 19">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="60" />
        <attnum name="radius" unit="m" val="50.0" />
        <attnum name="z start" unit="m" val="37.0" />
        <attnum name="z end" unit="m" val="42.0" />
        <attnum name="profil start tangent" unit="%" val="10"/>
        <attnum name="profil end tangent" unit="%" val="10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 20                -->
      <!--******************************-->
      <section name="straight 20">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="70.0" />
        <attnum name="z start" unit="m" val="42.0" />
        <attnum name="z end" unit="m" val="44.0" />
        <attnum name="profil start tangent" unit="%" val="10"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 21                -->
      <!--******************************-->
      <section name="curve 21">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="90.0" />
        <attnum name="radius" unit="m" val="40.0" />
        <attnum name="z start" unit="m" val="44.0" />
        <attnum name="z end" unit="m" val="40.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="-10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 22                -->
      <!--******************************-->
      <section name="curve 22">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="150" />
        <attnum name="radius" unit="m" val="40.0" />
        <attnum name="z start" unit="m" val="40.0" />
        <attnum name="z end" unit="m" val="30.0" />
        <attnum name="profil start tangent" unit="%" val="-10"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 23                -->
      <!--******************************-->
      <section name="straight 23">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="360.0" />
        <attnum name="z start" unit="m" val="30.0" />
        <attnum name="z end" unit="m" val="60.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 24                -->
      <!--******************************-->
      <section name="curve 24">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="90.0" />
        <attnum name="radius" unit="m" val="20.0" />
        <attnum name="z start" unit="m" val="60.0" />
        <attnum name="z end" unit="m" val="60.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 25                -->
      <!--******************************-->
      <section name="straight 25">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="100.0" />
        <attnum name="z start" unit="m" val="60.0" />
        <attnum name="z end" unit="m" val="60.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
          <attstr name="surface" val="a2-road" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="surface" val="a2-road" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
          <attstr name="surface" val="a2-road" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="surface" val="a2-road" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 26                -->
      <!--******************************-->
      <section name="curve 26">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="70.0" />
        <attnum name="radius" unit="m" val="50.0" />
        <attnum name="z start" unit="m" val="60.0" />
        <attnum name="z end" unit="m" val="55.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="-10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
          <attstr name="surface" val="a2-gravel" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="surface" val="a2-road-gravel" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
          <attstr name="surface" val="a2-gravel" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
          <attstr name="surface" val="a2-road-gravel" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 27                -->
      <!--******************************-->
      <section name="straight 27">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="112.0" />
        <attnum name="z start" unit="m" val="55.0" />
        <attnum name="z end" unit="m" val="40.0" />
        <attnum name="profil start tangent" unit="%" val="-10"/>
        <attnum name="profil end tangent" unit="%" val="-20"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 28                -->
      <!--******************************-->
      <section name="curve 28">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="50.0" />
        <attnum name="radius" unit="m" val="50.0" />
        <attnum name="z start" unit="m" val="40.0" />
        <attnum name="z end" unit="m" val="32.0" />
        <attnum name="profil start tangent" unit="%" val="-20"/>
        <attnum name="profil end tangent" unit="%" val="-20"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 29                -->
      <!--******************************-->
      <section name="straight 29">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="32.2" />
        <attnum name="z start" unit="m" val="32.0" />
        <attnum name="z end" unit="m" val="25.0" />
        <attnum name="profil start tangent" unit="%" val="-20"/>
        <attnum name="profil end tangent" unit="%" val="-15"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Barrier">
          <attnum name="width" unit="m" val="0.3" />
          <attnum name="height" unit="m" val="0.5" />
          <attstr name="surface" val="wall2" />
          <attstr name="style" val="curb" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Right Barrier">
          <attnum name="width" unit="m" val="0.3" />
          <attnum name="height" unit="m" val="0.5" />
          <attstr name="surface" val="wall2" />
          <attstr name="style" val="curb" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 30                -->
      <!--******************************-->
      <section name="curve 30">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="40.0" />
        <attnum name="radius" unit="m" val="50.0" />
        <attnum name="z start" unit="m" val="25.0" />
        <attnum name="z end" unit="m" val="20.0" />
        <attnum name="profil start tangent" unit="%" val="-15"/>
        <attnum name="profil end tangent" unit="%" val="-10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Left Barrier">
          <attnum name="width" unit="m" val="0.1" />
          <attnum name="height" unit="m" val="0.5" />
          <attstr name="surface" val="barrier" />
          <attstr name="style" val="fence" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <section name="Right Barrier">
          <attnum name="width" unit="m" val="0.1" />
          <attnum name="height" unit="m" val="0.5" />
          <attstr name="surface" val="barrier" />
          <attstr name="style" val="fence" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 31                -->
      <!--******************************-->
      <section name="straight 31">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="91.0" />
        <attnum name="z start" unit="m" val="20.0" />
        <attnum name="z end" unit="m" val="10.0" />
        <attnum name="profil start tangent" unit="%" val="-10"/>
        <attnum name="profil end tangent" unit="%" val="-10"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 32                -->
      <!--******************************-->
      <section name="curve 32">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="80.0" />
        <attnum name="radius" unit="m" val="80.0" />
        <attnum name="z start" unit="m" val="10.0" />
        <attnum name="z end" unit="m" val="6.0" />
        <attnum name="profil start tangent" unit="%" val="-10"/>
        <attnum name="profil end tangent" unit="%" val="-5"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="0.5" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 33                -->
      <!--******************************-->
      <section name="straight 33">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="49.5" />
        <attnum name="z start" unit="m" val="6.0" />
        <attnum name="z end" unit="m" val="4.0" />
        <attnum name="profil start tangent" unit="%" val="-5"/>
        <attnum name="profil end tangent" unit="%" val="-5"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="0.5" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 34                -->
      <!--******************************-->
      <section name="curve 34">
        <attstr name="type" val="rgt" />
        <attnum name="arc" unit="deg" val="90.0" />
        <attnum name="radius" unit="m" val="110.0" />
        <attnum name="z start" unit="m" val="4.0" />
        <attnum name="z end" unit="m" val="0.0" />
        <attnum name="profil start tangent" unit="%" val="-5"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 35                -->
      <!--******************************-->
      <section name="straight 35">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="42.0" />
        <attnum name="z start" unit="m" val="0.0" />
        <attnum name="z end" unit="m" val="0.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 36                -->
      <!--******************************-->
      <section name="curve 36">
        <attstr name="type" val="lft" />
        <attnum name="arc" unit="deg" val="180" />
        <attnum name="radius" unit="m" val="41.5" />
        <attnum name="z start" unit="m" val="0.0" />
        <attnum name="z end" unit="m" val="0.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 37                -->
      <!--******************************-->
      <section name="straight 37">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="50.0" />
        <attnum name="z start" unit="m" val="0.0" />
        <attnum name="z end" unit="m" val="0.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="15" />
          <attstr name="surface" val="a2-road" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="surface" val="a2-road" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
      <!--******************************-->
      <!--     Segment 38                -->
      <!--******************************-->
      <section name="straight 38">
        <attstr name="type" val="str" />
        <attnum name="lg" unit="m" val="150.1" />
        <attnum name="z start" unit="m" val="0.0" />
        <attnum name="z end" unit="m" val="0.0" />
        <attnum name="profil start tangent" unit="%" val="0"/>
        <attnum name="profil end tangent" unit="%" val="0"/>
        <!--Left part of segment-->
        <section name="Left Side">
          <attnum name="start width" unit="m" val="2" />
          <attnum name="end width" unit="m" val="2" />
        </section>
        <section name="Left Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="style" val="plan"/>
        </section>
        <!--End of left part-->
        <!--Right part of segment-->
        <section name="Right Side">
          <attnum name="start width" unit="m" val="15" />
          <attnum name="end width" unit="m" val="15" />
        </section>
        <section name="Right Border">
          <attnum name="width" unit="m" val="0.5" />
          <attnum name="height" unit="m" val="0.05" />
          <attstr name="surface" val="a2-road-pits" />
          <attstr name="style" val="plan" />
        </section>
        <!--End of right part-->
      </section>
    </section>
  </section>
  
  <section name="Cameras">
    <section name="cam 0">
      <attstr name="segment" val="straight 2"/>
      <attnum name="to right" val="15"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="4"/>
      <attstr name="fov start" val="straight 37"/>
      <attstr name="fov end" val="curve 4"/>
    </section>
    <section name="cam 1">
      <attstr name="segment" val="curve 5"/>
      <attnum name="to right" val="-6"/>
      <attnum name="to start" val="0.8"/>
      <attnum name="height" val="8"/>
      <attstr name="fov start" val="curve 4"/>
      <attstr name="fov end" val="straight 6"/>
    </section>
    <section name="cam 2">
      <attstr name="segment" val="curve 7"/>
      <attnum name="to right" val="10"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="4"/>
      <attstr name="fov start" val="straight 6"/>
      <attstr name="fov end" val="straight 9"/>
    </section>
    <section name="cam 3">
      <attstr name="segment" val="curve 10"/>
      <attnum name="to right" val="10"/>
      <attnum name="to start" val="1.1"/>
      <attnum name="height" val="4"/>
      <attstr name="fov start" val="straight 9"/>
      <attstr name="fov end" val="straight 11"/>
    </section>
    <section name="cam 4">
      <attstr name="segment" val="curve 12"/>
      <attnum name="to right" val="0"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="7"/>
      <attstr name="fov start" val="straight 11"/>
      <attstr name="fov end" val="straight 13"/>
    </section>
    <section name="cam 5">
      <attstr name="segment" val="curve 14"/>
      <attnum name="to right" val="10"/>
      <attnum name="to start" val="0.5"/>
      <attnum name="height" val="4"/>
      <attstr name="fov start" val="straight 13"/>
      <attstr name="fov end" val="straight 15"/>
    </section>
    <section name="cam 6">
      <attstr name="segment" val="curve 16"/>
      <attnum name="to right" val="0"/>
      <attnum name="to start" val="0.5"/>
      <attnum name="height" val="4"/>
      <attstr name="fov start" val="straight 15"/>
      <attstr name="fov end" val="straight 17"/>
    </section>
    <section name="cam 7">
      <attstr name="segment" val="curve 19"/>
      <attnum name="to right" val="0"/>
      <attnum name="to start" val="0.5"/>
      <attnum name="height" val="6"/>
      <attstr name="fov start" val="straight 17"/>
      <attstr name="fov end" val="curve 21"/>
    </section>
    <section name="cam 8">
      <attstr name="segment" val="curve 22"/>
      <attnum name="to right" val="10"/>
      <attnum name="to start" val="0.9"/>
      <attnum name="height" val="6"/>
      <attstr name="fov start" val="curve 21"/>
      <attstr name="fov end" val="straight 23"/>
    </section>
    <section name="cam 9">
      <attstr name="segment" val="curve 24"/>
      <attnum name="to right" val="0"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="6"/>
      <attstr name="fov start" val="straight 23"/>
      <attstr name="fov end" val="straight 25"/>
    </section>
    <section name="cam 10">
      <attstr name="segment" val="curve 26"/>
      <attnum name="to right" val="0"/>
      <attnum name="to start" val="0.5"/>
      <attnum name="height" val="4"/>
      <attstr name="fov start" val="straight 25"/>
      <attstr name="fov end" val="curve 28"/>
    </section>
    <section name="cam 11">
      <attstr name="segment" val="curve 32"/>
      <attnum name="to right" val="10"/>
      <attnum name="to start" val="0"/>
      <attnum name="height" val="4"/>
      <attstr name="fov start" val="curve 28"/>
      <attstr name="fov end" val="straight 33"/>
    </section>
    <section name="cam 12">
      <attstr name="segment" val="curve 34"/>
      <attnum name="to right" val="10"/>
      <attnum name="to start" val="0.8"/>
      <attnum name="height" val="4"/>
      <attstr name="fov start" val="straight 33"/>
      <attstr name="fov end" val="straight 35"/>
    </section>
    <section name="cam 13">
      <attstr name="segment" val="curve 36"/>
      <attnum name="to right" val="0"/>
      <attnum name="to start" val="1.5"/>
      <attnum name="height" val="4"/>
      <attstr name="fov start" val="straight 35"/>
      <attstr name="fov end" val="straight 37"/>
    </section>
  </section>
</params>

