<?xml version="1.0" encoding="UTF-8"?>
<!-- 
    file                 : eroad.xml
    created              : Wed Jan 19 19:07:30 CET 2000
    copyright            : (C) 1999-2005 by Eric Espie, Bernhard Wymann
    email                : torcs@free.fr
    version              : $Id: eroad.xml,v 1.9.2.1 2012/09/08 20:23:22 berniw Exp $
-->

<!--    This program is free software; you can redistribute it and/or modify  -->
<!--    it under the terms of the GNU General Public License as published by  -->
<!--    the Free Software Foundation; either version 2 of the License, or     -->
<!--    (at your option) any later version.                                   -->

<!DOCTYPE params SYSTEM "../../../src/libs/tgf/params.dtd" [
<!-- general definitions for tracks -->
<!ENTITY default-surfaces SYSTEM "../../../data/tracks/surfaces.xml">
<!ENTITY default-objects SYSTEM "../../../data/tracks/objects.xml">
]>

<params name="eroad" type="trackdef" mode="m">

	<section name="Header">
		<attstr name="name"        val="E-Road"/>
		<attstr name="category"    val="road"/>
		<attnum name="version"     val="4"/>
		<attstr name="author"      val="E. Espie, B. Wymann"/>
		<attstr name="description" val="Road Course"/>
	</section>

	<section name="Graphic">
		<attstr name="3d description" val="eroad.acc"/>
		<attstr name="background image" val="background.png"/>
		<attnum name="background type" val="4"/>

		<attnum name="background color R" val="0.5"/>
		<attnum name="background color G" val="0.5"/>
		<attnum name="background color B" val="0.55"/>

		<attnum name="ambient color R" val="0.1"/>
		<attnum name="ambient color G" val="0.1"/>
		<attnum name="ambient color B" val="0.05"/>

		<attnum name="diffuse color R" val="1"/>
		<attnum name="diffuse color G" val="1"/>
		<attnum name="diffuse color B" val="1"/>

		<attnum name="specular color R" val="0.1"/>
		<attnum name="specular color G" val="0.1"/>
		<attnum name="specular color B" val="0.1"/>


		<attnum name="light position x" val="-0"/>
		<attnum name="light position y" val="10000"/>
		<attnum name="light position z" val="3000"/>


		<section name="Environment Mapping">
			<section name="general">
				<attstr name="env map image" val="env.png"/>
			</section>
		</section>

		<section name="Terrain Generation">
			<attnum name="track step" unit="m" val="30"/>
			<attnum name="border margin" unit="m" val="100"/>
			<attnum name="border step" unit="m" val="60"/>
			<attnum name="border height" unit="m" val="20"/>
			<attstr name="orientation" val="counter-clockwise"/>
			<attstr name="elevation map" val="elevation-map.png"/>
			<attnum name="maximum altitude" val="60"/>
			<attnum name="minimum altitude" val="-30"/>

			<attnum name="group size" val="200"/>

			<section name="Object Maps">
				<section name="map 1">
					<attstr name="object map" val="object-map1.png"/>
				</section>
			</section>

		</section>



		<section name="Turn Marks">
			<attnum name="width" val="2.0" unit="m"/>
			<attnum name="height" val="2.0" unit="m"/>
			<attnum name="vertical space" val="1.0" unit="m"/>
			<attnum name="horizontal space" val="6.0" unit="m"/>
		</section>

	</section>



	<section name="Main Track">

		<attstr name="surface" val="asphalt-lines-bw1"/>
		<attnum name="width" unit="m" val="16.0"/>
		<attnum name="profil steps length" val="5" unit="m"/>
		<attnum name="raceline widthscale" val="1.4"/>
		<attnum name="raceline int" val="1.5"/>
		<attnum name="raceline ext" val="2"/>		

		<section name="Right Side">
			<attstr name="surface"  val="grass"/>
			<attnum name="width"    val="5.0"/>
			<attstr name="banking type" in="level,tangent" val="tangent"/>
		</section>

		<section name="Left Side">
			<attstr name="surface"  val="grass"/>
			<attnum name="width"    val="5.0"/>
			<attstr name="banking type" in="level,tangent" val="tangent"/>
		</section>

		<section name="Right Barrier">
			<attstr name="style" val="wall"/>
			<attnum name="height" val="0.6"/>
			<attnum name="width" val="0.3"/>
			<attstr name="surface" val="barrier-bw2"/>
		</section>

		<section name="Left Barrier">
			<attstr name="style" val="wall"/>
			<attnum name="height" val="0.6"/>
			<attnum name="width" val="0.3"/>
			<attstr name="surface" val="barrier-bw2"/>
		</section>

		<section name="Pits">
			<attstr name="side"   val="left"/>
			<attstr name="entry"  val="s4-1"/>
			<attstr name="start"  val="last"/>
			<attstr name="end"    val="start lane"/>
			<attstr name="exit"   val="s3"/>
			<attnum name="length" val="15" unit="m"/>
			<attnum name="width"  val="5" unit="m"/>
		</section>  <!-- PITS -->



		<section name="Track Segments">

			<section name="start lane">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="195"/>
				<attnum name="profil steps length" val="25" unit="m"/>

				<section name="Left Side">
					<!--attstr name="surface" val="asphalt-pits"/-->
					<attstr name="surface" val="asphalt-pits-bw1"/>
					<attnum name="start width" val="14.5"/>
					<attnum name="end width" val="14.5"/>
				</section>

				<section name="Left Border">
					<attstr name="surface" val="wall-torcs-left"/>
					<attstr name="style" val="wall"/>
					<attnum name="width" val="0.5"/>
					<attnum name="height" val="1.0"/>
				</section>

				<section name="Right Barrier">
					<attstr name="surface" val="wall-torcs-right"/>
					<attstr name="style" val="wall"/>
					<attnum name="width" val="0.5"/>
					<attnum name="height" val="1.0"/>
				</section>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
				</section>

			</section>



			<section name="s2">

				<attstr name="type" val="str"/>
				<attstr name="surface" val="asphalt-lines-pitl-bw1"/>

				<attnum name="lg" unit="m" val="10"/>
				<attnum name="profil steps length" val="25" unit="m"/>

				<section name="Left Side">
					<attnum name="start width" val="15"/>
					<attnum name="end width" val="15.0"/>
					<attstr name="surface" val="asphalt-lines-pite-bw1"/>
				</section>

				<section name="Left Border">
					<attnum name="width" val="0"/>
					<attstr name="style" val="plan"/>
				</section>


				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.6"/>
					<attnum name="width" val="0.3"/>
					<attstr name="surface" val="barrier-bw2"/>
				</section>

			</section>



			<section name="t1">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="100"/>
				<attnum name="arc" unit="deg" val="17"/>
				<attnum name="grade" unit="%" val="0"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-5cm-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.15"/>
					<attnum name="width" val="1.0"/>
				</section>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="4.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="s3">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="50"/>
				<attnum name="grade" unit="%" val="-1"/>
				<attnum name="profil end tangent" unit="%" val="-1"/>
				<attnum name="profil steps length" val="25" unit="m"/>

				<section name="Left Side">
					<attnum name="start width" val="15.0"/>
					<attnum name="end width" val="5.0"/>
					<attstr name="surface" val="asphalt-lines-pite-bw1"/>
				</section>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="5.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t2">

				<attstr name="type" val="lft"/>
				<attstr name="surface" val="asphalt-lines-bw1"/>
				<attnum name="radius" unit="m" val="100"/>
				<attnum name="arc" unit="deg" val="36"/>
				<attnum name="grade" unit="%" val="-3"/>
				<attnum name="profil end tangent" unit="%" val="-3"/>
				<attnum name="profil steps length" val="7" unit="m"/>

				<section name="Left Side">
					<attstr name="surface" val="grass"/>
				</section>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="width"    val="5.0"/>
					<attstr name="banking type" in="level,tangent" val="tangent"/>
				</section>

			</section>



			<section name="t3">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="400"/>
				<attnum name="arc" unit="deg" val="19"/>
				<attnum name="grade" unit="%" val="-7"/>
				<attnum name="profil end tangent" unit="%" val="-7"/>
				<attnum name="profil steps length" val="7" unit="m"/>
			</section>



			<section name="t5-1">
				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="70"/>
				<attnum name="arc" unit="deg" val="110"/>
				<attnum name="grade" unit="%" val="-5"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="profil steps length" val="7" unit="m"/>

				<section name="Right Side">
					<attstr name="surface" val="concrete"/>
					<attstr name="style" val="plan"/>
					<attnum name="end width" val="35.0"/>
				</section>

			</section>



			<section name="t5-1-2">
				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="70"/>
				<attnum name="arc" unit="deg" val="22"/>
				<attnum name="grade" unit="%" val="3"/>
				<attnum name="profil end tangent" unit="%" val="3"/>
				<attnum name="profil steps length" val="7" unit="m"/>

				<section name="Right Side">
					<attstr name="surface" val="concrete"/>
					<attstr name="style" val="plan"/>
					<attnum name="end width" val="5.0"/>
				</section>

			</section>



			<section name="t5-2">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="60"/>
				<attnum name="arc" unit="deg" val="42"/>
				<attnum name="grade" unit="%" val="5"/>
				<attnum name="profil end tangent" unit="%" val="5"/>
				<attnum name="profil steps length" val="7" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-5cm-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.15"/>
					<attnum name="width" val="1.0"/>
				</section>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="4.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t5-3">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="70"/>
				<attnum name="arc" unit="deg" val="32"/>
				<attnum name="grade" unit="%" val="7"/>
				<attnum name="profil end tangent" unit="%" val="7"/>
				<attnum name="profil steps length" val="7" unit="m"/>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="5.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t5-4">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="60"/>
				<attnum name="arc" unit="deg" val="35"/>
				<attnum name="grade" unit="%" val="9"/>
				<attnum name="profil end tangent" unit="%" val="9"/>
				<attnum name="profil steps length" val="7" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-5cm-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.15"/>
					<attnum name="width" val="1.0"/>
				</section>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="4.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t6-1">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="60"/>
				<attnum name="arc" unit="deg" val="32"/>
				<attnum name="grade" unit="%" val="7"/>
				<attnum name="profil end tangent" unit="%" val="7"/>
				<attnum name="profil steps length" val="7" unit="m"/>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="5.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t6-2">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="120"/>
				<attnum name="arc" unit="deg" val="75"/>
				<attnum name="grade" unit="%" val="4"/>
				<attnum name="profil end tangent" unit="%" val="4"/>
				<attnum name="profil steps length" val="10" unit="m"/>

			</section>



			<section name="t7">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="100"/>
				<attnum name="arc" unit="deg" val="110"/>
				<attnum name="grade" unit="%" val="2"/>
				<attnum name="profil end tangent" unit="%" val="2"/>
				<attnum name="profil steps length" val="10" unit="m"/>

			</section>



			<section name="t8">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="150"/>
				<attnum name="arc" unit="deg" val="80"/>
				<attnum name="grade" unit="%" val="0"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="profil steps length" val="10" unit="m"/>

			</section>



			<section name="t9">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="80"/>
				<attnum name="arc" unit="deg" val="30"/>
				<attnum name="grade" unit="%" val="4"/>
				<attnum name="profil end tangent" unit="%" val="4"/>
				<attnum name="profil steps length" val="10" unit="m"/>

			</section>



			<section name="t10">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="150"/>
				<attnum name="arc" unit="deg" val="70"/>
				<attnum name="grade" unit="%" val="5"/>
				<attnum name="profil end tangent" unit="%" val="2.0"/>
				<attnum name="profil steps length" val="10" unit="m"/>

			</section>



			<section name="t10-2">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="150"/>
				<attnum name="arc" unit="deg" val="20"/>
				<attnum name="grade" unit="%" val="1.0"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="profil steps length" val="10" unit="m"/>

			</section>


			<section name="s4">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="50"/>
				<attnum name="grade" unit="%" val="-1"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="profil steps length" val="10" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-5cm-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.05"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="3.0"/>
					<attnum name="end width"    val="8.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t11">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="50"/>
				<attnum name="arc" unit="deg" val="60"/>
				<attnum name="grade" unit="%" val="0"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Right Side">
					<attstr name="surface"  val="sand"/>
					<attnum name="start width"    val="10.0"/>
					<attnum name="end width"    val="40.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t11-2">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="50"/>
				<attnum name="arc" unit="deg" val="30"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Right Side">
					<attstr name="surface"  val="sand"/>
					<attnum name="end width"    val="1.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Barrier">
					<attstr name="surface" val="tire-wall"/>
					<attstr name="style" val="wall"/>
					<attnum name="width" val="2.0"/>
					<attnum name="height" val="2.0"/>
				</section>

			</section>



			<section name="t12-1">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="40"/>
				<attnum name="arc" unit="deg" val="80"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-5cm-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.15"/>
					<attnum name="width" val="1.0"/>
				</section>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="0.0"/>
					<attnum name="end width"    val="4.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.6"/>
					<attnum name="width" val="0.3"/>
					<attstr name="surface" val="barrier-bw2"/>
				</section>

			</section>



			<section name="t12-2">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="50"/>
				<attnum name="arc" unit="deg" val="10"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="5.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t13">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="40"/>
				<attnum name="arc" unit="deg" val="110"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-5cm-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.15"/>
					<attnum name="width" val="1.0"/>
				</section>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="4.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Side">
					<attstr name="surface"  val="concrete"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Barrier">
					<attstr name="surface" val="tire-wall"/>
					<attstr name="style" val="wall"/>
					<attnum name="width" val="2.0"/>
					<attnum name="height" val="2.0"/>
				</section>

			</section>



			<section name="t14-1">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="100"/>
				<attnum name="arc" unit="deg" val="20"/>
				<attnum name="profil steps length" val="10" unit="m"/>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="5.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Side">
					<attstr name="surface"  val="grass"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.6"/>
					<attnum name="width" val="0.3"/>
					<attstr name="surface" val="barrier-bw2"/>
				</section>

			</section>



			<section name="t14-2">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="40"/>
				<attnum name="arc" unit="deg" val="95"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Left Border">
					<attstr name="surface" val="curb-5cm-l"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.15"/>
					<attnum name="width" val="1.0"/>
				</section>

				<section name="Left Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="4.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t15-1">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="80"/>
				<attnum name="arc" unit="deg" val="18"/>
				<attnum name="profil steps length" val="8" unit="m"/>

				<section name="Left Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="5.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Border">
					<attnum name="width" val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t15-2">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="70"/>
				<attnum name="arc" unit="deg" val="30"/>
				<attnum name="grade" unit="%" val="-2"/>
				<attnum name="profil end tangent" unit="%" val="-2"/>
				<attnum name="profil steps length" val="7" unit="m"/>

			</section>



			<section name="t16">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="40"/>
				<attnum name="arc" unit="deg" val="130"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-5cm-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.15"/>
					<attnum name="width" val="1.0"/>
				</section>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="4.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t17-1">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="40"/>
				<attnum name="arc" unit="deg" val="16"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Right Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="5.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t17-2">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="90"/>
				<attnum name="arc" unit="deg" val="80"/>
				<attnum name="profil steps length" val="10" unit="m"/>

			</section>



			<section name="t18-1">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="40"/>
				<attnum name="arc" unit="deg" val="66"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Left Border">
					<attstr name="surface" val="curb-5cm-l"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.15"/>
					<attnum name="width" val="1.0"/>
				</section>

				<section name="Left Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="4.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t18-2">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="60"/>
				<attnum name="arc" unit="deg" val="54"/>
				<attnum name="profil steps length" val="7" unit="m"/>

				<section name="Left Side">
					<attstr name="surface"  val="grass"/>
					<attnum name="start width"    val="5.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Border">
					<attnum name="width" val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="t18-3">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="50"/>
				<attnum name="arc" unit="deg" val="66"/>
				<attnum name="profil steps length" val="7" unit="m"/>

			</section>



			<section name="t18-4">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="40"/>
				<attnum name="arc" unit="deg" val="57"/>
				<attnum name="profil steps length" val="5" unit="m"/>

			</section>



			<section name="s5">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="90"/>
				<attnum name="grade" unit="%" val="-3"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="profil steps length" val="20" unit="m"/>

			</section>



			<section name="t19-1">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="50"/>
				<attnum name="arc" unit="deg" val="90"/>
				<attnum name="grade" unit="%" val="0"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="profil steps length" val="7" unit="m"/>

			</section>



			<section name="t19-2">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="40"/>
				<attnum name="arc" unit="deg" val="47"/>
				<attnum name="profil steps length" val="5" unit="m"/>

			</section>



			<section name="t20">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="97"/>
				<attnum name="arc" unit="deg" val="114"/>
				<attnum name="banking end" unit="deg" val="3"/>
				<attnum name="profil steps length" val="10" unit="m"/>

			</section>



			<section name="t21">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="123.5165309"/>
				<attnum name="arc" unit="deg" val="45"/>
				<attnum name="z end" unit="m" val="0"/>
				<attnum name="banking end" unit="deg" val="0"/>
				<attnum name="profil steps length" val="10" unit="m"/>

			</section>



			<section name="s4-1">

				<attstr name="type" val="str"/>
				<attstr name="surface" val="asphalt-lines-pitl-bw1"/>
				<attnum name="lg" unit="m" val="72.8661194"/>
				<attnum name="profil steps length" val="20" unit="m"/>

				<section name="Left Side">
					<attnum name="end width" val="15.0"/>
					<attstr name="surface" val="asphalt-lines-pite-bw1"/>
				</section>

			</section>



			<section name="s4-2">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="10"/>
				<attnum name="profil steps length" val="20" unit="m"/>

			</section>



			<section name="last">

				<attstr name="type" val="str"/>
				<attstr name="surface" val="asphalt-lines-bw1"/>
				<attnum name="lg" unit="m" val="195"/>
				<attnum name="profil steps length" val="20" unit="m"/>

				<section name="Left Side">
					<attstr name="surface" val="asphalt-pits-bw1"/>
					<!--attstr name="surface" val="asphalt-pits"/-->
					<attnum name="start width" val="14.5"/>
					<attnum name="end width" val="14.5"/>
				</section>

				<section name="Left Border">
					<attstr name="surface" val="wall-torcs-left"/>
					<attstr name="style" val="wall"/>
					<attnum name="width" val="0.5"/>
					<attnum name="height" val="1.0"/>
				</section>

				<section name="Right Barrier">
					<attstr name="surface" val="wall-torcs-right"/>
					<attstr name="style" val="wall"/>
					<attnum name="width" val="0.5"/>
					<attnum name="height" val="1.0"/>
				</section>

			</section>

		</section>

	</section>



	<section name="Cameras">
		<section name="cam0">
			<attstr name="segment" val="start lane"/>
			<attnum name="to right" val="-5.0"/>
			<attnum name="to start" val="0"/>
			<attnum name="height" val="3"/>
			<attstr name="fov start" val="t21"/>
			<attstr name="fov end" val="t2"/>
		</section>

		<section name="cam1">
			<attstr name="segment" val="t5-1"/>
			<attnum name="to right" val="-30.0"/>
			<attnum name="to start" val="1"/>
			<attnum name="height" val="4"/>
			<attstr name="fov start" val="t2"/>
			<attstr name="fov end" val="t6-1"/>
		</section>

		<section name="cam2">
			<attstr name="segment" val="t7"/>
			<attnum name="to right" val="-20.0"/>
			<attnum name="to start" val="0.4"/>
			<attnum name="height" val="10"/>
			<attstr name="fov start" val="t6-1"/>
			<attstr name="fov end" val="t8"/>
		</section>

		<section name="cam3">
			<attstr name="segment" val="t9"/>
			<attnum name="to right" val="-20.0"/>
			<attnum name="to start" val="0"/>
			<attnum name="height" val="10"/>
			<attstr name="fov start" val="t8"/>
			<attstr name="fov end" val="t10-2"/>
		</section>

		<section name="cam4">
			<attstr name="segment" val="t11"/>
			<attnum name="to right" val="-20.0"/>
			<attnum name="to start" val="0.7"/>
			<attnum name="height" val="3"/>
			<attstr name="fov start" val="t10-2"/>
			<attstr name="fov end" val="t12-1"/>
		</section>

		<section name="cam5">
			<attstr name="segment" val="t13"/>
			<attnum name="to right" val="20.0"/>
			<attnum name="to start" val="0"/>
			<attnum name="height" val="3"/>
			<attstr name="fov start" val="t12-1"/>
			<attstr name="fov end" val="t14-2"/>
		</section>

		<section name="cam6">
			<attstr name="segment" val="t16"/>
			<attnum name="to right" val="-20.0"/>
			<attnum name="to start" val="0.0"/>
			<attnum name="height" val="8"/>
			<attstr name="fov start" val="t14-2"/>
			<attstr name="fov end" val="t18-2"/>
		</section>

		<section name="cam7">
			<attstr name="segment" val="t19-1"/>
			<attnum name="to right" val="-20.0"/>
			<attnum name="to start" val="1.1"/>
			<attnum name="height" val="5"/>
			<attstr name="fov start" val="t18-2"/>
			<attstr name="fov end" val="t19-2"/>
		</section>

		<section name="cam8">
			<attstr name="segment" val="t20"/>
			<attnum name="to right" val="-10.0"/>
			<attnum name="to start" val="0.75"/>
			<attnum name="height" val="2"/>
			<attstr name="fov start" val="t19-2"/>
			<attstr name="fov end" val="t21"/>
		</section>

	</section>


	<!-- Objects -->
	<section name="Objects">
		&default-objects;
	</section>  <!-- Objects -->

	<section name="Surfaces">
		&default-surfaces;

		<section name="asphalt-lines-bw1">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-l2bw1_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="50.0" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attstr name="bump name" val="bump-as.rgb"/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.001"/>

			<attnum name="roughness" val="0"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>



		<section name="asphalt-lines-pitl-bw1">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-l2bw1-pl_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="50.0" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attstr name="bump name" val="bump-as.rgb"/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.001"/>

			<attnum name="roughness" val="0"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>



		<section name="asphalt-lines-pite-bw1">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-l2bw1-pe_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="50.0" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val="bump-as.rgb"/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.001"/>

			<attnum name="roughness" val="0"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>



		<section name="asphalt-pits-bw1">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-bw1-pits_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.05"/>

			<attnum name="roughness" val="0"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>



		<section name="wall-torcs-left">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-wall-torcs1-left.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="12.0" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="0.05"/>
		</section>

		<section name="wall-torcs-right">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-wall-torcs1-right.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="12.0" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="0.05"/>
		</section>



		<section name="barrier-bw2">
			<attnum name="color R1" val="1.0"/>
			<attnum name="color G1" val="0.0"/>
			<attnum name="color B1" val="0.0"/>
			<attnum name="color R2" val="1.0"/>
			<attnum name="color G2" val="1.0"/>
			<attnum name="color B2" val="1.0"/>
			<attstr name="texture name" val="tr-barrier-bw2.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="10.0" unit="m"/>
			<attnum name="texture mipmap" val="4.0"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="0.0"/>

			<attnum name="roughness" val="0.03"/>
			<attnum name="roughness wavelength" val="4.0"/>
			<attnum name="dammage" val="10"/>
		</section>


	</section>


</params>


