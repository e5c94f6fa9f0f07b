<?xml version="1.0" encoding="UTF-8"?>

<!-- 
    file                 : trb1.xml
    created              : Sun Jan 24 02:07:34 CET 2010
    copyright            : (C) 2010 by Bernhard Wymann                         
    email                : berniw@bluewin.ch
    version              : $Id: trb1.xml,v 1.1.2.8 2014/03/18 09:11:18 berniw Exp $                                  
-->

<!--    This program is free software; you can redistribute it and/or modify  -->

<!--    it under the terms of the GNU General Public License as published by  -->

<!--    the Free Software Foundation; either version 2 of the License, or     -->

<!--    (at your option) any later version.                                   -->
<!DOCTYPE params SYSTEM "../../../../src/libs/tgf/params.dtd">

<params name="trb1" type="template">
  <section name="Car">
    <attstr name="category" val="trb1"/>
    <attnum name="body length" unit="m" min="4.35" max="5.0" val="4.7"/>
    <attnum name="body width" unit="m" min="1.94" max="1.95" val="1.94"/>
    <attnum name="body height" unit="m" min="1.04" max="1.19" val="1.1"/>

    <!-- collision bounding box -->
    <attnum name="overall length" unit="m" min="4.35" max="5.0" val="4.7"/>
    <attnum name="overall width" unit="m" min="1.94" max="1.95" val="1.94"/>
    <attnum name="mass" unit="kg" min="1150" max="1150" val="1150.0"/>
    <attnum name="GC height" unit="m" min="0.18" max="0.26" val="0.24"/>

    <!-- weight bias -->
    <attnum name="front-rear weight repartition" min="0.4" max="0.6" val="0.5"/>
    <attnum name="front right-left weight repartition" min="0.45" max="0.55" val="0.5"/>
    <attnum name="rear right-left weight repartition" min="0.45" max="0.55" val="0.5"/>

    <!-- used for inertia, indicates the good mass centering (lower values) -->
    <attnum name="mass repartition coefficient" min="0.4" max="0.7" val="0.6"/>
    <attnum name="fuel tank" unit="l" min="65.0" max="100.0" val="100.0"/>
    <attnum name="initial fuel" unit="l" min="1.0" max="100.0" val="100.0"/>
  </section>

  <section name="Aerodynamics">
    <attnum name="Cx" min="0.32" max="0.37" val="0.35"/>
    <attnum name="front area" unit="m2" min="1.8" max="2.1" val="2.0"/>
    <attnum name="front Clift" min="0.5" max="0.8" val="0.7"/>
    <attnum name="rear Clift" min="0.5" max="0.8" val="0.7"/>
  </section>

  <section name="Front Wing">
    <attnum name="area" unit="m2" min="0.23" max="0.4" val="0.3"/>
    <attnum name="angle" unit="deg" min="0" max="15" val="5"/>
    <attnum name="xpos" unit="m" min="0.0" max="2.5" val="2"/>
    <attnum name="zpos" unit="m" min="0.03" max="0.1" val="0.1"/>
  </section>

  <section name="Rear Wing">
    <attnum name="area" unit="m2" min="0.65" max="0.75" val="0.7"/>
    <attnum name="angle" unit="deg" min="0" max="20" val="10"/>
    <attnum name="xpos" unit="m" min="-2.5" max="0.0" val="-2.3"/>
    <attnum name="zpos" unit="m" min="0.9" max="1.15" val="1.0"/>
  </section>

  <section name="Engine">
    <attnum name="inertia" unit="kg.m2" val="0.20"/>
    <attnum name="revs maxi" unit="rpm" min="6000" max="10000" val="10000"/>
    <attnum name="revs limiter" unit="rpm" min="6000" max="10000" val="8500"/>
    <attnum name="tickover" unit="rpm" min="900" max="3000" val="1500"/>
    <attnum name="fuel cons factor" min="1.1" max="1.3" val="1.1"/>

    <section name="data points">
      <section name="1">
        <attnum name="rpm" unit="rpm" val="0"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

      <section name="2">
        <attnum name="rpm" unit="rpm" val="1000"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

      <section name="3">
        <attnum name="rpm" unit="rpm" val="2000"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

      <section name="4">
        <attnum name="rpm" unit="rpm" val="3000"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

      <section name="5">
        <attnum name="rpm" unit="rpm" val="4000"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

      <section name="6">
        <attnum name="rpm" unit="rpm" val="5000"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

      <section name="7">
        <attnum name="rpm" unit="rpm" val="6000"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

      <section name="8">
        <attnum name="rpm" unit="rpm" val="7000"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

      <section name="9">
        <attnum name="rpm" unit="rpm" val="8000"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

      <section name="10">
        <attnum name="rpm" unit="rpm" val="9000"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

      <section name="11">
        <attnum name="rpm" unit="rpm" val="10000"/>
        <attnum name="Tq" unit="N.m" min="0.0" max="700" val="700"/>
      </section>

    </section>
  </section>

  <section name="Clutch">

    <!-- pressure plate -->
    <attnum name="inertia" min="0.1" max="0.2" val="0.10" unit="kg.m2"/>
  </section>

  <section name="Gearbox">
    <attnum name="shift time" min="0.10" max="2.0" val="0.25" unit="s"/>
    <section name="gears">
      <section name="r">
        <attnum name="ratio" min="-6" max="-3" val="-4.0"/>
        <attnum name="inertia" val="0.0037"/>
        <attnum name="efficiency" val="0.957"/>
      </section>

      <section name="1">
        <attnum name="ratio" min="0.5" max="5" val="3.82"/>
        <attnum name="inertia" val="0.003"/>
        <attnum name="efficiency" val="0.955"/>
      </section>

      <section name="2">
        <attnum name="ratio" min="0.5" max="5" val="2.15"/>
        <attnum name="inertia" val="0.0037"/>
        <attnum name="efficiency" val="0.957"/>
      </section>

      <section name="3">
        <attnum name="ratio" min="0.5" max="5" val="1.56"/>
        <attnum name="inertia" val="0.0048"/>
        <attnum name="efficiency" val="0.950"/>
      </section>

      <section name="4">
        <attnum name="ratio" min="0.5" max="5" val="1.21"/>
        <attnum name="inertia" val="0.0064"/>
        <attnum name="efficiency" val="0.983"/>
      </section>

      <section name="5">
        <attnum name="ratio" min="0.5" max="5" val="0.97"/>
        <attnum name="inertia" val="0.0107"/>
        <attnum name="efficiency" val="0.948"/>
      </section>

      <section name="6">
        <attnum name="ratio" min="0.5" max="5" val="0.75"/>
        <attnum name="inertia" val="0.0150"/>
        <attnum name="efficiency" val="0.940"/>
      </section>
    </section>
  </section>

  <section name="Drivetrain">

    <!-- allowed values RWD, FWD, 4WD -->
    <attstr name="type" in="RWD, FWD, 4WD" val="RWD"/>

    <!-- drive shaft inertia -->
    <attnum name="inertia" min="0.007" val="0.0091" unit="kg.m2"/>
  </section>

  <section name="Steer">
    <attnum name="steer lock" unit="deg" min="9" max="21" val="21"/>
    <attnum name="max steer speed" unit="deg/s" min="360" max="360" val="360"/>
  </section>

  <section name="Brake System">
    <attnum name="front-rear brake repartition" min="0.3" max="0.7" val="0.65"/>
    <attnum name="max pressure" unit="kPa" min="5000" max="40000" val="20000"/>
  </section>

  <section name="Front Axle">
    <attnum name="xpos" min="0.5" max="2.5" val="1.104"/>
    <attnum name="inertia" unit="kg.m2" val="0.0056"/>
    <attnum name="roll center height" unit="m" min="0.05" max="0.22" val="0.1"/>
  </section>

  <section name="Rear Axle">
    <attnum name="xpos" min="-2.5" max="-0.5" val="-1.469"/>
    <attnum name="inertia" unit="kg.m2" val="0.0080"/>
    <attnum name="roll center height" unit="m" min="0.05" max="0.22" val="0.1"/>
  </section>

  <section name="Front Differential">

    <!-- type of differential : SPOOL (locked), FREE, LIMITED SLIP -->
    <attstr name="type" in="NONE,LIMITED SLIP" val="NONE"/>
  </section>

  <section name="Rear Differential">

    <!-- type of differential : SPOOL (locked), FREE, LIMITED SLIP -->
    <attstr name="type" in="SPOOL,LIMITED SLIP" val="LIMITED SLIP"/>
    <attnum name="inertia" unit="kg.m2" val="0.0488"/>
    <attnum name="ratio" min="1" max="10" val="3.444"/>
    <attnum name="efficiency" min=".9" max="1.0" val="0.9625"/>
  </section>

  <section name="Front Right Wheel">
    <attnum name="ypos" unit="m" max="-0.5" min="-0.9" val="-0.81"/>
    <attnum name="rim diameter" unit="in" min="18" max="18" val="18.0"/>
    <attnum name="tire width" unit="mm" min="135" max="335" val="335"/>
    <attnum name="tire height-width ratio" min="0.3" max="0.8" val=".30"/>
    <attnum name="inertia" unit="kg.m2" val="1.2200"/>

    <!-- initial ride height -->
    <attnum name="ride height" unit="mm" min="70" max="120" val="100"/>
    <attnum name="toe" unit="deg" min="-5" max="5" val="0"/>

    <!-- Adherence -->
    <attnum name="stiffness" min="5.0" max="30.0" val="30.0"/>
    <attnum name="dynamic friction" unit="%" min="20" max="90" val="80"/>
    <attnum name="mu" min="1.4" max="1.6" val="1.5"/>
  </section>

  <section name="Front Left Wheel">
    <attnum name="ypos" unit="m" min="0.5" max="0.9" val="0.81"/>
    <attnum name="rim diameter" unit="in" min="18" max="18" val="18.0"/>
    <attnum name="tire width" unit="mm" min="135" max="335" val="335"/>
    <attnum name="tire height-width ratio" min="0.3" max="0.8" val=".30"/>
    <attnum name="inertia" unit="kg.m2" val="1.2200"/>

    <!-- initial ride height -->
    <attnum name="ride height" unit="mm" min="70" max="120" val="100"/>
    <attnum name="toe" unit="deg" min="-5" max="5" val="0"/>

    <!-- Adherence -->
    <attnum name="stiffness" min="5.0" max="30.0" val="30.0"/>
    <attnum name="dynamic friction" unit="%" min="20" max="90" val="80"/>
    <attnum name="mu" min="1.4" max="1.6" val="1.5"/>
  </section>

  <section name="Rear Right Wheel">
    <attnum name="ypos" unit="m" max="-0.5" min="-0.9" val="-0.81"/>
    <attnum name="rim diameter" unit="in" min="18" max="18" val="18.0"/>
    <attnum name="tire width" unit="mm" min="135" max="355" val="335"/>
    <attnum name="tire height-width ratio" min="0.3" max="0.8" val=".30"/>
    <attnum name="inertia" min="1.2" max="1.3" val="1.2200" unit="kg.m2"/>

    <!-- initial ride height -->
    <attnum name="ride height" unit="mm" min="70" max="120" val="100"/>
    <attnum name="toe" unit="deg" min="-5" max="5" val="0"/>

    <!-- Adherence -->
    <attnum name="stiffness" min="5.0" max="30.0" val="30.0"/>
    <attnum name="dynamic friction" unit="%" min="20" max="90" val="80"/>
    <attnum name="mu" min="1.4" max="1.6" val="1.5"/>
  </section>

  <section name="Rear Left Wheel">
    <attnum name="ypos" unit="m" min="0.5" max="0.9" val="0.81"/>
    <attnum name="rim diameter" unit="in" min="18" max="18" val="18.0"/>
    <attnum name="tire width" unit="mm" min="135" max="355" val="335"/>
    <attnum name="tire height-width ratio" min="0.3" max="0.8" val=".30"/>
    <attnum name="inertia" unit="kg.m2" min="1.2" max="1.3" val="1.2200"/>

    <!-- initial ride height -->
    <attnum name="ride height" unit="mm" min="70" max="120" val="100"/>
    <attnum name="toe" unit="deg" min="-5" max="5" val="0"/>

    <!-- Adherence -->
    <attnum name="stiffness" min="5.0" max="30.0" val="30.0"/>
    <attnum name="dynamic friction" unit="%" min="20" max="90" val="80"/>
    <attnum name="mu" min="1.4" max="1.6" val="1.5"/>
  </section>

  <section name="Front Anti-Roll Bar">
    <attnum name="spring" unit="lbs/in" min="0" max="5000" val="0"/>
  </section>

  <section name="Rear Anti-Roll Bar">
    <attnum name="spring" unit="lbs/in" min="0" max="5000" val="0"/>
  </section>

  <section name="Front Right Suspension">
    <attnum name="spring" unit="lbs/in" min="500" max="10000" val="5500"/>
    <attnum name="suspension course" unit="m" min="0.2" max="0.3" val="0.2"/>
    <attnum name="bellcrank" min="1" max="1.5" val="1"/>
    <attnum name="packers" unit="mm" min="0" max="50" val="0"/>
    <attnum name="slow bump" unit="lbs/in/s" min="50" max="1000" val="80"/>
    <attnum name="slow rebound" unit="lbs/in/s" min="50" max="1000" val="80"/>
    <attnum name="fast bump" unit="lbs/in/s" min="10" max="200" val="100"/>
    <attnum name="fast rebound" unit="lbs/in/s" min="10" max="200" val="100"/>
  </section>

  <section name="Front Left Suspension">
    <attnum name="spring" unit="lbs/in" min="500" max="10000" val="5500"/>
    <attnum name="suspension course" unit="m" min="0.2" max="0.3" val="0.2"/>
    <attnum name="bellcrank" min="1" max="1.5" val="1"/>
    <attnum name="packers" unit="mm" min="0" max="50" val="0"/>
    <attnum name="slow bump" unit="lbs/in/s" min="50" max="1000" val="80"/>
    <attnum name="slow rebound" unit="lbs/in/s" min="50" max="1000" val="80"/>
    <attnum name="fast bump" unit="lbs/in/s" min="10" max="200" val="100"/>
    <attnum name="fast rebound" unit="lbs/in/s" min="10" max="200" val="100"/>
  </section>

  <section name="Rear Right Suspension">
    <attnum name="spring" unit="lbs/in" min="500" max="10000" val="5500"/>
    <attnum name="suspension course" unit="m" min="0.2" max="0.3" val="0.2"/>
    <attnum name="bellcrank" min="1" max="1.5" val="1"/>
    <attnum name="packers" unit="mm" min="0" max="50" val="0"/>
    <attnum name="slow bump" unit="lbs/in/s" min="50" max="1000" val="80"/>
    <attnum name="slow rebound" unit="lbs/in/s" min="50" max="1000" val="80"/>
    <attnum name="fast bump" unit="lbs/in/s" min="10" max="200" val="100"/>
    <attnum name="fast rebound" unit="lbs/in/s" min="10" max="200" val="100"/>
  </section>

  <section name="Rear Left Suspension">
    <attnum name="spring" unit="lbs/in" min="500" max="10000" val="5500"/>
    <attnum name="suspension course" unit="m" min="0.2" max="0.3" val="0.2"/>
    <attnum name="bellcrank" min="1" max="1.5" val="1"/>
    <attnum name="packers" unit="mm" min="0" max="50" val="0"/>
    <attnum name="slow bump" unit="lbs/in/s" min="50" max="1000" val="80"/>
    <attnum name="slow rebound" unit="lbs/in/s" min="50" max="1000" val="80"/>
    <attnum name="fast bump" unit="lbs/in/s" min="10" max="200" val="100"/>
    <attnum name="fast rebound" unit="lbs/in/s" min="10" max="200" val="100"/>
  </section>

  <section name="Front Right Brake">
    <attnum name="disk diameter" min="100" max="380" val="380" unit="mm"/>
    <attnum name="piston area" min="25" max="80" val="50" unit="cm2"/>
    <attnum name="mu" min="0.1" max="0.5" val="0.45"/>
    <attnum name="inertia" min="0.07" max="0.13" val="0.1241" unit="kg.m2"/>
  </section>

  <section name="Front Left Brake">
    <attnum name="disk diameter" min="100" max="380" val="380" unit="mm"/>
    <attnum name="piston area" min="25" max="80" val="50" unit="cm2"/>
    <attnum name="mu" min="0.1" max="0.5" val="0.45"/>
    <attnum name="inertia" min="0.07" max="0.13" val="0.1241" unit="kg.m2"/>
  </section>

  <section name="Rear Right Brake">
    <attnum name="disk diameter" min="100" max="380" val="280" unit="mm"/>
    <attnum name="piston area" min="25" max="80" val="50" unit="cm2"/>
    <attnum name="mu" min="0.1" max="0.5" val="0.45"/>
    <attnum name="inertia" min="0.07" max="0.13" val="0.1241" unit="kg.m2"/>
  </section>

  <section name="Rear Left Brake">
    <attnum name="disk diameter" min="100" max="380" val="280" unit="mm"/>
    <attnum name="piston area" min="25" max="80" val="50" unit="cm2"/>
    <attnum name="mu" min="0.1" max="0.5" val="0.45"/>
    <attnum name="inertia" min="0.07" max="0.13" val="0.1241" unit="kg.m2"/>
  </section>
</params>
