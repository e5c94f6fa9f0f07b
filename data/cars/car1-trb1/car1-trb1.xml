<?xml version="1.0" encoding="UTF-8"?>
<!-- 
	 file                 : car1-trb1.xml
	 created              : Thu Sep 21 20:37:54 CET 2006
	 copyright            : (C) 2006 by Bernhard Wymann
	 email                : berniw@bluewin.ch
	 version              : $Id: car1-trb1.xml,v 1.3.2.10 2014/03/17 18:17:16 berniw Exp $
	 -->

<!--    This program is free software; you can redistribute it and/or modify  -->
<!--    it under the terms of the GNU General Public License as published by  -->
<!--    the Free Software Foundation; either version 2 of the License, or     -->
<!--    (at your option) any later version.                                   -->

<!DOCTYPE params SYSTEM "../../../../src/libs/tgf/params.dtd">

<params name="car1-trb1" type="template">
	<section name="Driver">
		
		<!-- Position of the driver -->
		<attnum name="xpos" val="0.75" unit="m"/>
		<attnum name="ypos" val="0.00" unit="m"/>
		<attnum name="zpos" val="0.95" unit="m"/>
	</section>
	
	
	<section name="Sound">
		<attstr name="engine sample" val="f360.wav"/>
		<attnum name="rpm scale" val="1.0"/>
	</section>
	
	
	<section name="Graphic Objects">
		<attstr name="env" val="car1-trb1.acc"/>
		<attstr name="wheel texture" val="tex-wheel.rgb"/>
		<attstr name="shadow texture" val="shadow.rgb"/>
		<attstr name="tachometer texture" val="rpm8500.rgb"/>
		<attnum name="tachometer min value" val="0" unit="rpm"/>
		<attnum name="tachometer max value" val="10000" unit="rpm"/>
		<attstr name="speedometer texture" val="speed360.rgb"/>
		<attnum name="speedometer min value" val="0" unit="km/h"/>
		<attnum name="speedometer max value" val="360" unit="km/h"/>
		
		<attstr name="3d wheel basename" val="wheel"/>
		<attstr name="3d wheel directory"  in="trb1-1,trb1-2,trb1-3,trb1-4,trb1-5,trb1-6" val="trb1-5"/>

		
		<section name="Ranges">
			<section name="1">
				<attnum name="threshold" val="0"/>
				<attstr name="car" val="car1-trb1.acc"/>
				<attstr name="wheels" val="yes"/>
			</section>
		</section>
		
		<section name="Light">
			<section name="1">
				<attstr name="type" val="brake2"/>
				<attnum name="xpos" val="-2.18"/>
				<attnum name="ypos" val="0.57"/>
				<attnum name="zpos" val="0.61"/>
				<attnum name="size" val="0.13"/>
			</section>
			<section name="2">
				<attstr name="type" val="brake2"/>
				<attnum name="xpos" val="-2.18"/>
				<attnum name="ypos" val="-0.57"/>
				<attnum name="zpos" val="0.61"/>
				<attnum name="size" val="0.13"/>
			</section>
			<section name="3">
				<attstr name="type" val="rear"/>
				<attnum name="xpos" val="-2.11"/>
				<attnum name="ypos" val="0.78"/>
				<attnum name="zpos" val="0.60"/>
				<attnum name="size" val="0.1"/>
			</section>
			<section name="4">
				<attstr name="type" val="rear"/>
				<attnum name="xpos" val="-2.11"/>
				<attnum name="ypos" val="-0.78"/>
				<attnum name="zpos" val="0.60"/>
				<attnum name="size" val="0.1"/>
			</section>
			<section name="5">
				<attstr name="type" val="rear"/>
				<attnum name="xpos" val="-2.18"/>
				<attnum name="ypos" val="0.57"/>
				<attnum name="zpos" val="0.61"/>
				<attnum name="size" val="0.1"/>
			</section>
			<section name="6">
				<attstr name="type" val="rear"/>
				<attnum name="xpos" val="-2.18"/>
				<attnum name="ypos" val="-0.57"/>
				<attnum name="zpos" val="0.61"/>
				<attnum name="size" val="0.1"/>
			</section>
			<section name="7">
				<attstr name="type" val="head1"/>
				<attnum name="xpos" val="1.78"/>
				<attnum name="ypos" val="0.735"/>
				<attnum name="zpos" val="0.52"/>
				<attnum name="size" val="0.10"/>
			</section>
			<section name="8">
				<attstr name="type" val="head1"/>
				<attnum name="xpos" val="1.78"/>
				<attnum name="ypos" val="-0.735"/>
				<attnum name="zpos" val="0.52"/>
				<attnum name="size" val="0.10"/>
			</section>
			<section name="9">
				<attstr name="type" val="head1"/>
				<attnum name="xpos" val="1.85"/>
				<attnum name="ypos" val="0.615"/>
				<attnum name="zpos" val="0.505"/>
				<attnum name="size" val="0.07"/>
			</section>
			<section name="10">
				<attstr name="type" val="head2"/>
				<attnum name="xpos" val="1.85"/>
				<attnum name="ypos" val="0.615"/>
				<attnum name="zpos" val="0.505"/>
				<attnum name="size" val="0.07"/>
			</section>
			<section name="11">
				<attstr name="type" val="head1"/>
				<attnum name="xpos" val="1.85"/>
				<attnum name="ypos" val="-0.615"/>
				<attnum name="zpos" val="0.505"/>
				<attnum name="size" val="0.07"/>
			</section>
			<section name="12">
				<attstr name="type" val="head2"/>
				<attnum name="xpos" val="1.85"/>
				<attnum name="ypos" val="-0.615"/>
				<attnum name="zpos" val="0.505"/>
				<attnum name="size" val="0.07"/>
			</section>
		</section>	
	</section>
	
	<section name="Car">
		<attstr name="category" val="trb1"/>
		<attnum name="body length" unit="m" min="4.5" max="5.0" val="4.52"/>
		<attnum name="body width" unit="m" min="0.8" max="2.0" val="1.94"/>
		<attnum name="body height" unit="m" min="1.1" max="1.7" val="1.1"/>
		
		<!-- collision bounding box -->
		<attnum name="overall length" unit="m" min="4.5" max="5.0" val="4.52"/>
		<attnum name="overall width" unit="m" min="1.2" max="2.0" val="1.94"/>
		<attnum name="mass" unit="kg" val="1150.0"/>
		<attnum name="GC height" unit="m" val="0.25"/>
		
		<!-- weight bias -->
		<attnum name="front-rear weight repartition" val="0.52"/>
		<attnum name="front right-left weight repartition" min="0.3" max="0.7" val="0.5"/>
		<attnum name="rear right-left weight repartition" min="0.3" max="0.7" val="0.5"/>
		
		<!-- used for inertia, indicates the good mass centering (lower values) -->
		<attnum name="mass repartition coefficient" val="0.62"/>
		<attnum name="fuel tank" unit="l" val="94.0"/>
		<attnum name="initial fuel" unit="l" min="1.0" max="94.0" val="94.0"/>
	</section>
	
	<section name="Exhaust">
		<!-- for flames -->
		<attnum name="power" val="1.5"/>
		<section name="1">
			<attnum name="xpos" val="-2.33"/>
			<attnum name="ypos" val="-0.65"/>
			<attnum name="zpos" val="0.28"/>
		</section>
		
		<section name="2">
			<attnum name="xpos" val="-2.33"/>
			<attnum name="ypos" val="0.65"/>
			<attnum name="zpos" val="0.28"/>
		</section>
	</section>
	
	<section name="Aerodynamics">
		<attnum name="Cx" min="0.20" max="2.0" val="0.35"/>
		<attnum name="front area" unit="m2" min="1.0" max="3.0" val="1.92"/>
		<attnum name="front Clift" min="0.0" max="1.5" val="0.69"/>
		<attnum name="rear Clift" min="0.0" max="1.5" val="0.7"/>
	</section>
	
	<section name="Front Wing">
		<attnum name="area" unit="m2" val="0.25"/>
		<attnum name="angle" unit="deg" min="0" max="12" val="6"/>
		<attnum name="xpos" unit="m" val="2.20"/>
		<attnum name="zpos" unit="m" val="0.04"/>
	</section>
	
	<section name="Rear Wing">
		<attnum name="area" unit="m2" min="0" max="1.0" val="0.7"/>
		<attnum name="angle" unit="deg" min="0" max="18" val="14"/>
		<attnum name="xpos" unit="m" min="-2.5" max="-1.0" val="-2.01"/>
		<attnum name="zpos" unit="m" min="0.1" max="1.5" val="0.99"/>
	</section>
	
	
	<!-- Same engine for every one -->
	<section name="Engine">
		<attnum name="revs maxi" unit="rpm" min="7921" max="10000" val="10000"/>
		<attnum name="revs limiter" unit="rpm" min="7000" max="9152" val="9152"/>
		<attnum name="tickover" unit="rpm" min="900" max="2519" val="900"/>
		<attnum name="fuel cons factor" min="1.1" max="1.3" val="1.19"/>
		<attstr name="turbo" val="true"/>
		<attnum name="turbo rpm" unit="rpm" val="3000"/>
		<attnum name="turbo factor" val="1.0"/>
		<attnum name="turbo lag" val="0.5"/>
		<section name="data points">
			<section name="1">
				<attnum name="rpm" unit="rpm" val="0"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="100.0" val="100.0"/>
			</section>
			
			<section name="2">
				<attnum name="rpm" unit="rpm" val="1000"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="160.0" val="160.0"/>
			</section>
			
			<section name="3">
				<attnum name="rpm" unit="rpm" val="2000"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="190.0" val="190.0"/>
			</section>
			
			<section name="4">
				<attnum name="rpm" unit="rpm" val="3000"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="280.0" val="280.0"/>
			</section>
			
			<section name="5">
				<attnum name="rpm" unit="rpm" val="4000"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="350" val="350"/>
			</section>
			
			<section name="6">
				<attnum name="rpm" unit="rpm" val="5000"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="405.0" val="405.0"/>
			</section>
			
			<section name="7">
				<attnum name="rpm" unit="rpm" val="6000"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="443.0" val="443.0"/>
			</section>
			
			<section name="8">
				<attnum name="rpm" unit="rpm" val="7000"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="465.0" val="465.0"/>
			</section>
			
			<section name="9">
				<attnum name="rpm" unit="rpm" val="8000"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="483.0" val="483.0"/>
			</section>
			
			<section name="10">
				<attnum name="rpm" unit="rpm" val="9000"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="415.0" val="415.0"/>
			</section>
			
			<section name="11">
				<attnum name="rpm" unit="rpm" val="10000"/>
				<attnum name="Tq" unit="N.m" min="0.0" max="360.0" val="360.0"/>
			</section>
		</section>
	</section>
	
	<section name="Clutch">
		
		<!-- pressure plate -->
		<attnum name="inertia" unit="kg.m2" val="0.1150"/>
	</section>
	
	<section name="Gearbox">
		<attnum name="shift time" unit="s" val="0.15"/>
		<section name="gears">
			<section name="r">
				<attnum name="ratio" min="-6" max="-3" val="-4.0"/>
				<attnum name="inertia" val="0.0037"/>
				<attnum name="efficiency" val="0.957"/>
			</section>
			
			<section name="1">
				<attnum name="ratio" min="0" max="5" val="3.0"/>
				<attnum name="inertia" val="0.003"/>
				<attnum name="efficiency" val="0.955"/>
			</section>
			
			<section name="2">
				<attnum name="ratio" min="0" max="5" val="1.9"/>
				<attnum name="inertia" val="0.0037"/>
				<attnum name="efficiency" val="0.957"/>
			</section>
			
			<section name="3">
				<attnum name="ratio" min="0" max="5" val="1.4"/>
				<attnum name="inertia" val="0.0048"/>
				<attnum name="efficiency" val="0.950"/>
			</section>
			
			<section name="4">
				<attnum name="ratio" min="0" max="5" val="1.1"/>
				<attnum name="inertia" val="0.0064"/>
				<attnum name="efficiency" val="0.983"/>
			</section>
			
			<section name="5">
				<attnum name="ratio" min="0" max="5" val=".9"/>
				<attnum name="inertia" val="0.0107"/>
				<attnum name="efficiency" val="0.948"/>
			</section>
			
			<section name="6">
				<attnum name="ratio" min="0" max="5" val="0.77"/>
				<attnum name="inertia" val="0.0150"/>
				<attnum name="efficiency" val="0.940"/>
			</section>
		</section>
	</section>
	
	<section name="Drivetrain">
		
		<!-- allowed values RWD, FWD, 4WD -->
		<attstr name="type" val="RWD"/>
		
		<!-- drive shaft inertia -->
		<attnum name="inertia" unit="kg.m2" val="0.0091"/>
	</section>
	
	<section name="Steer">
		<attnum name="steer lock" unit="deg" min="1" max="21" val="21"/>
		<attnum name="max steer speed" unit="deg/s" min="1" max="360" val="360"/>
	</section>
	
	<section name="Brake System">
		<attnum name="front-rear brake repartition" min="0.3" max="0.7" val="0.54"/>
		<attnum name="max pressure" unit="kPa" min="5000" max="40000" val="29000"/>
	</section>
	
	<section name="Front Axle">
		<attnum name="xpos" min="0.5" max="2.5" val="1.22"/>
		<attnum name="inertia" unit="kg.m2" val="0.0056"/>
		<attnum name="roll center height" unit="m" min="0" max="0.5" val="0.07"/>

		<attnum name="spring" unit="lbs/in" min="0" max="40000" val="0"/>
		<attnum name="suspension course" unit="mm" min="0" max="60" val="0"/>
		<attnum name="slow bump" unit="lbs/in/s" min="0" max="1000" val="0"/>
		<attnum name="slow rebound" unit="lbs/in/s" min="0" max="1000" val="0"/>
	</section>
	
	<section name="Rear Axle">
		<attnum name="xpos" min="-2.5" max="-0.5" val="-1.42"/>
		<attnum name="inertia" unit="kg.m2" val="0.0080"/>
		<attnum name="roll center height" unit="m" min="0" max="0.5" val="0.09"/>
		
		<attnum name="spring" unit="lbs/in" min="0" max="40000" val="0"/>
		<attnum name="suspension course" unit="mm" min="0" max="60" val="0"/>
		<attnum name="slow bump" unit="lbs/in/s" min="0" max="1000" val="0"/>
		<attnum name="slow rebound" unit="lbs/in/s" min="0" max="1000" val="0"/>
	</section>
		
	<section name="Rear Differential">		
		<!-- type of differential : SPOOL (locked), FREE, LIMITED SLIP -->
		<attstr name="type" in="SPOOL,FREE,LIMITED SLIP" val="LIMITED SLIP"/>
		<attnum name="inertia" unit="kg.m2" val="0.0488"/>
		<attnum name="ratio" min="1" max="10" val="4.5"/>
		<attnum name="efficiency" val="0.9625"/>

		<attnum name="max slip bias" min="0.0" max="0.5" val="0.03"/>
		<attnum name="locking input torque" min="500" max="90000" val="5000"/>
		<attnum name="locking brake input torque" min="150" max="90000" val="1500"/>
	</section>
	
	<section name="Front Right Wheel">
		<attnum name="ypos" unit="m" val="-0.84"/>
		<attnum name="rim diameter" unit="in" val="18.0"/>
		<attnum name="tire width" unit="mm" val="255"/>
		<attnum name="tire height-width ratio" val=".40"/>
		<attnum name="inertia" unit="kg.m2" val="1.2200"/>
		<attnum name="ride height" unit="mm" min="70" max="120" val="90"/>
		<attnum name="toe" unit="deg" min="-1" max="1" val="0"/>
		<attnum name="stiffness" min="20.0" max="30.0" val="20.0"/>
		<attnum name="camber" min="-5" max="-3" unit="deg" val="-4"/>
		<attnum name="dynamic friction" unit="%" val="80"/>
		<attnum name="mu" val="1.6"/>
	</section>
	
	<section name="Front Left Wheel">
		<attnum name="ypos" unit="m" val="0.84"/>
		<attnum name="rim diameter" unit="in" val="18.0"/>
		<attnum name="tire width" unit="mm" val="255"/>
		<attnum name="tire height-width ratio" val=".40"/>
		<attnum name="inertia" unit="kg.m2" val="1.2200"/>
		<attnum name="ride height" unit="mm" min="70" max="120" val="90"/>
		<attnum name="toe" unit="deg" min="-1" max="1" val="0"/>
		<attnum name="stiffness" min="20.0" max="30.0" val="20.0"/>
		<attnum name="camber" min="-5" max="-3" unit="deg" val="-4"/>
		<attnum name="dynamic friction" unit="%" val="80"/>
		<attnum name="mu" val="1.6"/>
	</section>
	
	<section name="Rear Right Wheel">
		<attnum name="ypos" unit="m" val="-0.80"/>
		<attnum name="rim diameter" unit="in" val="18.0"/>
		<attnum name="tire width" unit="mm" val="330"/>
		<attnum name="tire height-width ratio" val=".30"/>
		<attnum name="inertia" unit="kg.m2" val="1.2200"/>
		<attnum name="ride height" unit="mm" min="70" max="120" val="105"/>
		<attnum name="stiffness" min="20.0" max="30.0" val="20.0"/>
		<attnum name="camber" min="-5" max="-2" unit="deg" val="-3"/>
		<attnum name="dynamic friction" unit="%" val="80"/>
		<attnum name="mu" val="1.6"/>
		<attnum name="toe" unit="deg" min="-1" max="1" val="0"/>
	</section>
	
	<section name="Rear Left Wheel">
		<attnum name="ypos" unit="m" val="0.80"/>
		<attnum name="rim diameter" unit="in" val="18.0"/>
		<attnum name="tire width" unit="mm" val="330"/>
		<attnum name="tire height-width ratio" val=".30"/>
		<attnum name="inertia" unit="kg.m2" val="1.2200"/>
		<attnum name="ride height" unit="mm" min="70" max="120" val="105"/>
		<attnum name="stiffness" min="20.0" max="30.0" val="20.0"/>
		<attnum name="camber" min="-5" max="-2" unit="deg" val="-3"/>
		<attnum name="dynamic friction" unit="%" val="80"/>
		<attnum name="mu" val="1.6"/>
		<attnum name="toe" unit="deg" min="-1" max="1" val="0"/>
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
		<attnum name="bellcrank" min="1" max="1.5" val="1.1"/>
		<attnum name="packers" unit="mm" min="0" max="50" val="0"/>
		<attnum name="slow bump" unit="lbs/in/s" min="50" max="1000" val="400"/>
		<attnum name="slow rebound" unit="lbs/in/s" min="50" max="1000" val="300"/>
		<attnum name="fast bump" unit="lbs/in/s" min="10" max="200" val="60"/>
		<attnum name="fast rebound" unit="lbs/in/s" min="10" max="200" val="60"/>
	</section>
	
	<section name="Front Left Suspension">
		<attnum name="spring" unit="lbs/in" min="500" max="10000" val="5500"/>
		<attnum name="suspension course" unit="m" min="0.2" max="0.3" val="0.2"/>
		<attnum name="bellcrank" min="1" max="1.5" val="1.1"/>
		<attnum name="packers" unit="mm" min="0" max="50" val="0"/>
		<attnum name="slow bump" unit="lbs/in/s" min="50" max="1000" val="400"/>
		<attnum name="slow rebound" unit="lbs/in/s" min="50" max="1000" val="300"/>
		<attnum name="fast bump" unit="lbs/in/s" min="10" max="200" val="60"/>
		<attnum name="fast rebound" unit="lbs/in/s" min="10" max="200" val="60"/>
	</section>
	
	<section name="Rear Right Suspension">
		<attnum name="spring" unit="lbs/in" min="500" max="10000" val="5500"/>
		<attnum name="suspension course" unit="m" min="0.2" max="0.3" val="0.2"/>
		<attnum name="bellcrank" min="1" max="1.5" val="1.1"/>
		<attnum name="packers" unit="mm" min="0" max="50" val="0"/>
		<attnum name="slow bump" unit="lbs/in/s" min="50" max="1000" val="300"/>
		<attnum name="slow rebound" unit="lbs/in/s" min="50" max="1000" val="400"/>
		<attnum name="fast bump" unit="lbs/in/s" min="10" max="200" val="60"/>
		<attnum name="fast rebound" unit="lbs/in/s" min="10" max="200" val="60"/>
	</section>
	
	<section name="Rear Left Suspension">
		<attnum name="spring" unit="lbs/in" min="500" max="10000" val="5500"/>
		<attnum name="suspension course" unit="m" min="0.2" max="0.3" val="0.2"/>
		<attnum name="bellcrank" min="1" max="1.5" val="1.1"/>
		<attnum name="packers" unit="mm" min="0" max="50" val="0"/>
		<attnum name="slow bump" unit="lbs/in/s" min="50" max="1000" val="300"/>
		<attnum name="slow rebound" unit="lbs/in/s" min="50" max="1000" val="400"/>
		<attnum name="fast bump" unit="lbs/in/s" min="10" max="200" val="60"/>
		<attnum name="fast rebound" unit="lbs/in/s" min="10" max="200" val="60"/>
	</section>
	
	<section name="Front Right Brake">
		<attnum name="disk diameter" unit="mm" min="100" max="380" val="380"/>
		<attnum name="piston area" unit="cm2" val="50"/>
		<attnum name="mu" val="0.4"/>
		<attnum name="inertia" unit="kg.m2" val="0.1241"/>
	</section>
	
	<section name="Front Left Brake">
		<attnum name="disk diameter" unit="mm" min="100" max="380" val="380"/>
		<attnum name="piston area" unit="cm2" val="50"/>
		<attnum name="mu" val="0.4"/>
		<attnum name="inertia" unit="kg.m2" val="0.1241"/>
	</section>
	
	<section name="Rear Right Brake">
		<attnum name="disk diameter" unit="mm" min="100" max="380" val="330"/>
		<attnum name="piston area" unit="cm2" val="25"/>
		<attnum name="mu" val="0.4"/>
		<attnum name="inertia" unit="kg.m2" val="0.0714"/>
	</section>
	
	<section name="Rear Left Brake">
		<attnum name="disk diameter" unit="mm" min="100" max="380" val="330"/>
		<attnum name="piston area" unit="cm2" val="25"/>
		<attnum name="mu" val="0.4"/>
		<attnum name="inertia" unit="kg.m2" val="0.0714"/>
	</section>
</params>
