<?xml version="1.0" encoding="UTF-8"?>
<!--
    file                 : aalborg.xml
    created              : Sun Mar 19 00:14:31 CET 2000
    copyright            : (C) 2000-2005 by Eric Espie, Bernhard Wymann
    email                : torcs@free.fr
    version              : $Id: aalborg.xml,v 1.8.2.1 2012/09/08 14:00:21 berniw Exp $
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

<params name="aalborg" type="param" mode="mw">


	<section name="Header">
		<attstr name="name"        val="Aalborg"/>
		<attstr name="category"    val="road"/>
		<attnum name="version"     val="4"/>
		<attstr name="author"      val="E. Espie, B. Wymann"/>
		<attstr name="description" val="Track layout created by T. Thellefsen for RARS"/>
	</section>

	<section name="Graphic">
		<attstr name="3d description" val="aalborg.acc"/>
		<attstr name="background image" val="background.png"/>
		<attnum name="background type" val="4"/>

		<attnum name="background color R" val="0.5"/>
		<attnum name="background color G" val="0.5"/>
		<attnum name="background color B" val="0.55"/>

		<attnum name="ambient color R" val="0.2"/>
		<attnum name="ambient color G" val="0.2"/>
		<attnum name="ambient color B" val="0.2"/>

		<attnum name="diffuse color R" val="1"/>
		<attnum name="diffuse color G" val="1"/>
		<attnum name="diffuse color B" val="1"/>

		<attnum name="specular color R" val="0.1"/>
		<attnum name="specular color G" val="0.1"/>
		<attnum name="specular color B" val="0.1"/>

		<attnum name="light position x" val="-10000"/>
		<attnum name="light position y" val="10000"/>
		<attnum name="light position z" val="7000"/>

		<section name="Terrain Generation">
			<attnum name="track step" unit="m" val="10"/>
			<attnum name="border margin" unit="m" val="100"/>
			<attnum name="border step" unit="m" val="30"/>
			<attnum name="border height" unit="m" val="20"/>
			<attstr name="orientation" val="clockwise"/>
			<attnum name="maximum altitude" val="100"/>
			<attnum name="minimum altitude" val="-20"/>
			<attnum name="group size" val="200"/>
			<attstr name="surface" val="grass-aa"/>

			<section name="Object Maps">
				<section name="map 1">
					<attstr name="object map" val="object-map.png"/>
				</section>
			</section>

		</section>
	</section>



	<section name="Main Track">
		<attnum name="width"   val="10.0"/>
		<attstr name="surface" val="asphalt-aa-bw1"/>
		<attnum name="profil steps length" val="9" unit="m"/>
		<attnum name="raceline widthscale" val="1.5"/>
		<attnum name="raceline int" val="1.5"/>
		<attnum name="raceline ext" val="2"/>		

		<section name="Left Side">
			<attnum name="width" val="3.0" unit="m"/>
			<attstr name="surface" val="asphalt-aa-1-l"/>
			<attstr name="banking type" in="level,tangent" val="tangent"/>
		</section>

		<section name="Right Side">
			<attnum name="width" val="3.0" unit="m"/>
			<attstr name="surface" val="asphalt-aa-bw1-pit"/>
			<attstr name="banking type" in="level,tangent" val="tangent"/>
		</section>

		<section name="Right Barrier">
			<attstr name="style" val="wall"/>
			<attnum name="height" val="0.6"/>
			<attnum name="width" val="0.3"/>
			<attstr name="surface" val="barrier-aa-1-bw"/>
		</section>

		<section name="Left Barrier">
			<attstr name="style" val="wall"/>
			<attnum name="height" val="0.6"/>
			<attnum name="width" val="0.3"/>
			<attstr name="surface" val="barrier-aa-1-bw"/>
		</section>

		<section name="Pits">
			<attstr name="side"   val="right"/>
			<attstr name="entry"  val="400"/>
			<attstr name="start"  val="403"/>
			<attstr name="end"    val="10"/>
			<attstr name="exit"   val="11"/>
			<attnum name="length" val="15" unit="m"/>
			<attnum name="width"  val="5" unit="m"/>
		</section>  <!-- PITS -->



		<section name="Track Segments">
			<!-- first segment -->


			<section name="10">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="120.0"/>
				<attnum name="z start" val="0"/>
				<attnum name="grade" unit="%" val="-3"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil end tangent" unit="%" val="-4"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Right Side">
					<attstr name="surface" val="asphalt-aa-bw1-pit"/>
					<attnum name="start width" val="10"/>
				</section>

				<section name="Left Side">
					<attnum name="width" val="2.0" unit="m"/>
				</section>

			</section>



			<section name="11">

				<attstr name="type" val="str"/>
				<attstr name="surface" val="asphalt-aa-bw1-lo"/>
				<attnum name="lg" unit="m" val="59.94125"/>
				<attnum name="banking end" unit="deg" val="2.0"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Right Side">
					<attstr name="surface" val="asphalt-aa-bw1-pre"/>
					<attnum name="end width" val="2.0"/>
				</section>

			</section>



			<section name="20">

				<attstr name="type" val="rgt"/>
				<attstr name="surface" val="asphalt-aa-bw1"/>
				<attnum name="grade" unit="%" val="0"/>
				<attnum name="radius" unit="m" val="12.192"/>
				<attnum name="arc" unit="deg" val="45"/>
				<attnum name="profil steps length" val="3" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-aa-bw-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width"    val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Side">
					<attnum name="end width"    val="15.0"/>
				</section>

			</section>



			<section name="22">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="12.192"/>
				<attnum name="arc" unit="deg" val="30"/>
				<attnum name="profil steps length" val="3" unit="m"/>

			</section>



			<section name="30">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="20.00"/>
				<attnum name="profil steps length" val="10" unit="m"/>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width" val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Side">
					<attnum name="end width"    val="2.0"/>
				</section>

			</section>



			<section name="32">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="71.44"/>
				<attnum name="profil steps length" val="10" unit="m"/>

			</section>



			<section name="40">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="192.024"/>
				<attnum name="arc" unit="deg" val="15"/>
				<attnum name="banking end" unit="deg" val="0.0"/>
				<attnum name="profil steps length" val="9" unit="m"/>

			</section>



			<section name="50">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="27.432"/>
				<attnum name="banking end" unit="deg" val="-1.0"/>
				<attnum name="profil steps length" val="9" unit="m"/>

			</section>



			<section name="60">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="15.24"/>
				<attnum name="arc" unit="deg" val="90"/>
				<attnum name="profil steps length" val="3" unit="m"/>

				<section name="Left Border">
					<attstr name="surface" val="curb-aa-bw-l"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Left Side">
					<attnum name="start width"    val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="70">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="68.58"/>
				<attnum name="banking end" unit="deg" val="0.0"/>
				<attnum name="grade" unit="%" val="-3"/>
				<attnum name="profil end tangent" unit="%" val="-3"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Left Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Left Side">
					<attnum name="start width"    val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="80">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="15.24"/>
				<attnum name="arc" unit="deg" val="135"/>
				<attnum name="profil steps length" val="3" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-aa-bw-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width"    val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="90">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="45.72"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width" val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="100">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="12.192"/>
				<attnum name="arc" unit="deg" val="90"/>
				<attnum name="profil steps length" val="3" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-aa-bw-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width"    val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="110">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="36.576"/>
				<attnum name="arc" unit="deg" val="45"/>
				<attnum name="profil steps length" val="4" unit="m"/>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width" val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="120">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="6.096"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="profil steps length" val="9" unit="m"/>

			</section>



			<section name="130">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="12.192"/>
				<attnum name="arc" unit="deg" val="90"/>
				<attnum name="grade" unit="%" val="0"/>
				<attnum name="profil steps length" val="3" unit="m"/>

				<section name="Left Border">
					<attstr name="surface" val="curb-aa-bw-l"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Left Side">
					<attnum name="start width"    val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="140">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="18.3873"/>
				<attnum name="profil steps length" val="10" unit="m"/>

				<section name="Left Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Left Side">
					<attnum name="start width"    val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="150">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="36.576"/>
				<attnum name="arc"    unit="deg" val="40"/>
				<attnum name="profil steps length" val="5" unit="m"/>

			</section>



			<section name="160">

				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="274.32"/>
				<attnum name="arc"    unit="deg"  val="20"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Left Side">
					<attnum name="end width"    val="10.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Side">
					<attnum name="end width"    val="10.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="170">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="15.576"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="3.0"/>
					<attnum name="width" val="0.3"/>
					<attstr name="surface" val="wall-aa-2-bw"/>
				</section>

			</section>

			<section name="171">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="6.0"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="3.0"/>
					<attnum name="width" val="0.3"/>
					<attstr name="surface" val="wall-aa-1-bw"/>
				</section>

			</section>




			<section name="172">
				<attstr name="type" val="str"/>
				<attstr name="surface" val="asphalt-aa-bw2-s"/>
				<attnum name="lg" unit="m" val="15.0"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Left Side">
					<attstr name="surface" val="asphalt-g-aa-1-l"/>
				</section>

				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="3.0"/>
					<attnum name="width" val="0.3"/>
					<attstr name="surface" val="wall-aa-2-bw"/>
				</section>

			</section>



			<section name="180">
				<attstr name="type" val="rgt"/>
				<attstr name="surface" val="asphalt-aa-bw2"/>
				<attnum name="radius" unit="m" val="18.288"/>
				<attnum name="arc"    unit="deg"  val="90"/>
				<attnum name="profil steps length" val="3" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-aa-bw-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.2"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width"    val="8.0"/>
					<attstr name="surface" val="asphalt-aa-r-bw2"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Side">
					<attstr name="surface" val="grass-2-aa-bw1-l"/>
				</section>

			</section>



			<section name="190">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="626.364"/>
				<attnum name="arc"    unit="deg"  val="27"/>
				<attnum name="profil steps length" val="15" unit="m"/>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width" val="10.0"/>
					<attstr name="surface" val="asphalt-aa-r-bw2"/>
					<attstr name="style" val="plan"/>
				</section>

				<!--section name="Left Side">
					<attstr name="surface" val="grass-2-aa-bw1-l"/>
				</section-->

			</section>



			<section name="200">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="374.904"/>
				<attnum name="arc"    unit="deg"  val="15"/>
				<attnum name="profil steps length" val="15" unit="m"/>

				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.6"/>
					<attnum name="width" val="0.3"/>
					<attstr name="surface" val="barrier-aa-1-bw"/>
				</section>

			</section>



			<section name="210">

				<attstr name="type" val="str"/>
				<attnum name="lg"   unit="m" val="131.304"/>
				<attnum name="profil steps length" val="15" unit="m"/>

				<section name="Right Side">
					<attnum name="end width"    val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="215">

				<attstr name="type" val="str"/>
				<attnum name="lg"   unit="m" val="15.0"/>
				<attstr name="surface" val="asphalt-aa-bw2-e"/>
				<attnum name="profil steps length" val="15" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-aa-bw-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Right Side">
					<attstr name="surface" val="asphalt-aa-bw1-pre"/>
					<attnum name="start width"    val="0"/>
				</section>

				<section name="Left Side">
					<attstr name="surface" val="asphalt-g-aa-2-l"/>
				</section>

			</section>



			<section name="220">
				<attstr name="type" val="rgt"/>
				<attstr name="surface" val="asphalt-aa-bw1"/>
				<attnum name="radius" unit="m" val="12.192"/>
				<attnum name="arc"    unit="deg"  val="90"/>
				<attnum name="profil steps length" val="3" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-aa-bw-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<!--section name="Right Side">
					<attnum name="start width"    val="1.0"/>
					<attstr name="style" val="plan"/>
				</section-->

				<section name="Left Side">
					<attstr name="surface" val="asphalt-aa-1-l"/>
				</section>

				<section name="Left Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="3.0"/>
					<attnum name="width" val="0.3"/>
					<attstr name="surface" val="wall-aa-2-bw"/>
				</section>

			</section>



			<section name="230">
				<attstr name="type" val="str"/>
				<attnum name="lg"   unit="m" val="27.432"/>
				<attnum name="grade" unit="%" val="6"/>
				<attnum name="profil end tangent" unit="%" val="6"/>
				<attnum name="profil steps length" val="6" unit="m"/>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width" val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Side">
					<attnum name="end width"    val="8.7"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="240">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="164.592"/>
				<attnum name="arc"    unit="deg"  val="30"/>
				<attnum name="profil steps length" val="6" unit="m"/>

				<section name="Left Side">
					<attnum name="end width"    val="5.9"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="250">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="36.576"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="grade" unit="%" val="3"/>
				<attnum name="profil steps length" val="6" unit="m"/>

				<section name="Left Side">
					<attnum name="end width"    val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="260">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="64.008"/>
				<attnum name="arc"    unit="deg"  val="52"/>
				<attnum name="grade" unit="%" val="0"/>
				<attnum name="profil steps length" val="5" unit="m"/>

			</section>



			<section name="270">
				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="15.24"/>
				<attnum name="arc"    unit="deg"  val="90"/>
				<attnum name="profil steps length" val="3" unit="m"/>

				<section name="Left Border">
					<attstr name="surface" val="curb-aa-bw-l"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Left Side">
					<attnum name="start width"    val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="280">

				<attstr name="type" val="str"/>
				<attnum name="lg"   unit="m" val="192.024"/>
				<attnum name="profil steps length" val="20" unit="m"/>

    			<section name="Left Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Left Side">
					<attnum name="start width"    val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Side">
					<attnum name="end width"    val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="290">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="39.624"/>
				<attnum name="arc"    unit="deg"  val="80"/>
				<attnum name="profil steps length" val="5" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-aa-bw-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width"    val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="300">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="15.24"/>
				<attnum name="arc"    unit="deg"  val="100"/>
				<attnum name="profil steps length" val="3" unit="m"/>

			</section>



			<section name="310">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="15.24"/>
				<attnum name="arc"    unit="deg"  val="95"/>
				<attnum name="profil steps length" val="3" unit="m"/>


				<section name="Left Border">
					<attstr name="surface" val="curb-aa-bw-l"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Left Side">
					<attnum name="start width"    val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width" val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="320">

				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="54.864"/>
				<attnum name="profil steps length" val="15" unit="m"/>

				<section name="Left Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Left Side">
					<attnum name="start width"    val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="330">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="131.064"/>
				<attnum name="arc"    unit="deg"  val="45"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Left Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.6"/>
					<attnum name="width" val="0.3"/>
					<attstr name="surface" val="barrier-aa-1-bw"/>
				</section>

			</section>



			<section name="340">
				<attstr name="type" val="str"/>
				<attnum name="lg"   unit="m" val="30.48"/>
				<attnum name="profil steps length" val="9" unit="m"/>

			</section>



			<section name="350">
				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="123.444"/>
				<attnum name="arc"    unit="deg"  val="17"/>
				<attnum name="profil steps length" val="9" unit="m"/>

			</section>



			<section name="360">
				<attstr name="type" val="str"/>
				<attnum name="lg"   unit="m" val="60.96"/>
				<attnum name="banking end" unit="deg" val="1.0"/>
				<attnum name="profil steps length" val="9" unit="m"/>
			</section>



			<section name="370">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="15.24"/>
				<attnum name="arc"    unit="deg"  val="45"/>
				<attnum name="profil steps length" val="3" unit="m"/>

				<section name="Right Border">
					<attstr name="surface" val="curb-aa-bw-r"/>
					<attstr name="style" val="curb"/>
					<attnum name="height" val="0.0"/>
					<attnum name="width" val="2.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width"    val="0.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Left Side">
					<attnum name="end width"    val="15.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="372">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="15.24"/>
				<attnum name="arc"    unit="deg"  val="126"/>
				<attnum name="profil steps length" val="3" unit="m"/>

				<section name="Left Side">
					<attnum name="end width"    val="2.0"/>
					<attstr name="style" val="plan"/>
				</section>

			</section>



			<section name="380">

				<attstr name="type" val="str"/>
				<attnum name="lg"   unit="m" val="48.768"/>
				<attnum name="grade" unit="%" val="-2"/>
				<attnum name="banking end" unit="deg" val="-5.0"/>
				<attnum name="profil steps length" val="6" unit="m"/>

				<section name="Right Border">
					<attnum name="width" val="0.0"/>
				</section>

				<section name="Right Side">
					<attnum name="start width" val="2.0"/>
				</section>

			</section>



			<section name="390">

				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="66.92901"/>
				<attnum name="arc"    unit="deg"  val="104"/>
				<!--attnum name="profil end tangent" unit="%" val="0"/-->
				<attnum name="grade" unit="%" val="-3"/>
				<attnum name="banking end" unit="deg" val="-3.0"/>
				<attnum name="profil steps length" val="6" unit="m"/>

    			<section name="Right Side">
					<attnum name="end width" val="10"/>
				</section>

			</section>



			<section name="400">

				<attstr name="type" val="str"/>
				<attstr name="surface" val="asphalt-aa-bw1-lo"/>
				<attnum name="lg"   unit="m" val="58.434202"/>
				<attnum name="banking end" unit="deg" val="0.0"/>
				<attnum name="profil end tangent" unit="%" val="0"/>
				<attnum name="grade" unit="%" val="0"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Right Side">
					<attstr name="surface" val="asphalt-aa-bw1-pre"/>
					<attnum name="end width" val="10"/>
				</section>

			</section>


			<section name="403">

				<attstr name="type" val="str"/>
				<attstr name="surface" val="asphalt-aa-bw1"/>
				<attnum name="lg"   unit="m" val="120.0"/>
				<attnum name="z end" val="0"/>
				<attnum name="profil steps length" val="9" unit="m"/>

				<section name="Left Side">
					<attnum name="end width" val="3.0"/>
					<attstr name="style" val="plan"/>
				</section>

				<section name="Right Side">
					<attstr name="surface" val="asphalt-aa-bw1-pit"/>
				</section>

			</section>

		</section>

	</section>



	<section name="Cameras">

		<section name="cam0">
			<attstr name="segment" val="20"/>
			<attnum name="to right" val="22.0"/>
			<attnum name="to start" val="0.7"/>
			<attnum name="height" val="3"/>
			<attstr name="fov start" val="10"/>
			<attstr name="fov end" val="60"/>
		</section>

		<section name="cam1">
			<attstr name="segment" val="80"/>
			<attnum name="to right" val="14.0"/>
			<attnum name="to start" val="1.17"/>
			<attnum name="height" val="4"/>
			<attstr name="fov start" val="60"/>
			<attstr name="fov end" val="100"/>
		</section>

		<section name="cam2">
			<attstr name="segment" val="130"/>
			<attnum name="to right" val="-3.0"/>
			<attnum name="to start" val="0.8"/>
			<attnum name="height" val="4"/>
			<attstr name="fov start" val="100"/>
			<attstr name="fov end" val="160"/>
		</section>

		<section name="cam3">
			<attstr name="segment" val="180"/>
			<attnum name="to right" val="25.0"/>
			<attnum name="to start" val="0.8"/>
			<attnum name="height" val="3"/>
			<attstr name="fov start" val="160"/>
			<attstr name="fov end" val="200"/>
		</section>

		<section name="cam4">
			<attstr name="segment" val="215"/>
			<attnum name="to right" val="21.0"/>
			<attnum name="to start" val="14"/>
			<attnum name="height" val="4"/>
			<attstr name="fov start" val="200"/>
			<attstr name="fov end" val="250"/>
		</section>

		<section name="cam5">
			<attstr name="segment" val="270"/>
			<attnum name="to right" val="-14.0"/>
			<attnum name="to start" val="0.3"/>
			<attnum name="height" val="4"/>
			<attstr name="fov start" val="250"/>
			<attstr name="fov end" val="290"/>
		</section>

		<section name="cam6">
			<attstr name="segment" val="300"/>
			<attnum name="to right" val="-12.0"/>
			<attnum name="to start" val="0.3"/>
			<attnum name="height" val="4"/>
			<attstr name="fov start" val="290"/>
			<attstr name="fov end" val="320"/>
		</section>

		<section name="cam7">
			<attstr name="segment" val="330"/>
			<attnum name="to right" val="12.0"/>
			<attnum name="to start" val="0.6"/>
			<attnum name="height" val="1.8"/>
			<attstr name="fov start" val="320"/>
			<attstr name="fov end" val="340"/>
		</section>

		<section name="cam8">
			<attstr name="segment" val="372"/>
			<attnum name="to right" val="30.0"/>
			<attnum name="to start" val="0.3"/>
			<attnum name="height" val="2"/>
			<attstr name="fov start" val="340"/>
			<attstr name="fov end" val="380"/>
		</section>

		<section name="cam9">
			<attstr name="segment" val="390"/>
			<attnum name="to right" val="-13.0"/>
			<attnum name="to start" val="1.2"/>
			<attnum name="height" val="-2.0"/>
			<attstr name="fov start" val="380"/>
			<attstr name="fov end" val="10"/>
		</section>

	</section>


	<section name="Surfaces">
		&default-surfaces;

		<section name="asphalt-aa-bw1">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-aa-bw1_n.rgb"/>
			<!--attstr name="texture name" val="tr-asphalt-aa-nl-bw1_n.rgb"/-->
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.001"/>

			<attnum name="roughness" val="0"/>
			<attnum name="roughness wavelength" val="1.0"/>
      	</section>

		<section name="asphalt-aa-1-l">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-aa-l_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.001"/>

			<attnum name="roughness" val="0"/>
			<attnum name="roughness wavelength" val="1.0"/>
      	</section>

		<section name="asphalt-g-aa-1-l">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-to-g-aa-l_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.001"/>

			<attnum name="roughness" val="0"/>
			<attnum name="roughness wavelength" val="1.0"/>
      	</section>

		<section name="asphalt-g-aa-2-l">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-g-to-asphalt-aa-l_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.001"/>

			<attnum name="roughness" val="0"/>
			<attnum name="roughness wavelength" val="1.0"/>
      	</section>

		<section name="asphalt-aa-bw2-s">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-aa-bw2-s_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.15"/>
			<attnum name="rolling resistance" val="0.002"/>

			<attnum name="roughness" val="0.007"/>
			<attnum name="roughness wavelength" val="0.9"/>
      	</section>

		<section name="asphalt-aa-bw2-e">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-aa-bw2-e_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.15"/>
			<attnum name="rolling resistance" val="0.002"/>

			<attnum name="roughness" val="0.007"/>
			<attnum name="roughness wavelength" val="0.7"/>
      	</section>

		<section name="asphalt-aa-bw2">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-aa-bw2_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.1"/>
			<attnum name="rolling resistance" val="0.004"/>

			<attnum name="roughness" val="0.015"/>
			<attnum name="roughness wavelength" val="0.7"/>
      	</section>

		<section name="asphalt-aa-r-bw2">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-2-aa-r_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.1"/>
			<attnum name="rolling resistance" val="0.004"/>

			<attnum name="roughness" val="0.015"/>
			<attnum name="roughness wavelength" val="0.7"/>
      	</section>

		<section name="asphalt-aa-bw1-lo">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-aa-ro-bw1_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.001"/>

			<attnum name="roughness" val="0"/>
			<attnum name="roughness wavelength" val="1.0"/>
      	</section>

		<section name="asphalt-aa-bw1-pre">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-aa-pe-bw1_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.1"/>
			<attnum name="rolling resistance" val="0.001"/>

			<attnum name="roughness" val="0.007"/>
			<attnum name="roughness wavelength" val="1.0"/>
      	</section>

		<section name="asphalt-aa-bw1-pit">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-asphalt-aa-pt-bw1_n.rgb"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.1"/>
			<attnum name="rolling resistance" val="0.001"/>

			<attnum name="roughness" val="0.007"/>
			<attnum name="roughness wavelength" val="1.0"/>
      	</section>

		<section name="grass-2-aa-bw1-l">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-grass-aa-l_n.rgb"/>
			<!--attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/-->
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="0.6"/>
			<attnum name="rolling resistance" val="0.01"/>

			<attnum name="roughness" val="0.03"/>
			<attnum name="roughness wavelength" val="1.2"/>
      	</section>

		<section name="curb-aa-bw-r">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-curb-bw-aa-r.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="4.0" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.4"/>
			<attnum name="rolling resistance" val="0.0025"/>

			<attnum name="roughness" val="0.05"/>
			<attnum name="roughness wavelength" val="0.3"/>
		</section>

		<section name="curb-aa-bw-l">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="tr-curb-bw-aa-r.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="4.0" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="1.4"/>
			<attnum name="rolling resistance" val="0.0025"/>

			<attnum name="roughness" val="0.05"/>
			<attnum name="roughness wavelength" val="0.3"/>
		</section>

		<section name="barrier-aa-1-bw">
			<attnum name="color R1" val="1.0"/>
			<attnum name="color G1" val="0.0"/>
			<attnum name="color B1" val="0.0"/>
			<attnum name="color R2" val="1.0"/>
			<attnum name="color G2" val="1.0"/>
			<attnum name="color B2" val="1.0"/>
			<attstr name="texture name" val="tr-barrier-aa-1.rgb"/>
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

		<section name="wall-aa-1-bw">
			<attnum name="color R1" val="1.0"/>
			<attnum name="color G1" val="0.0"/>
			<attnum name="color B1" val="0.0"/>
			<attnum name="color R2" val="1.0"/>
			<attnum name="color G2" val="1.0"/>
			<attnum name="color B2" val="1.0"/>
			<attstr name="texture name" val="tarmac-wall-1-g2.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<!--attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/-->
			<attnum name="texture size" val="6.0" unit="m"/>
			<attnum name="texture mipmap" val="4.0"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="0.0"/>

			<attnum name="roughness" val="0.03"/>
			<attnum name="roughness wavelength" val="4.0"/>
			<attnum name="dammage" val="10"/>
		</section>

		<section name="wall-aa-2-bw">
			<attnum name="color R1" val="1.0"/>
			<attnum name="color G1" val="0.0"/>
			<attnum name="color B1" val="0.0"/>
			<attnum name="color R2" val="1.0"/>
			<attnum name="color G2" val="1.0"/>
			<attnum name="color B2" val="1.0"/>
			<attstr name="texture name" val="tarmac-wall-2-g2.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<!--attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/-->
			<attnum name="texture size" val="6.0" unit="m"/>
			<attnum name="texture mipmap" val="4.0"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="0.0"/>

			<attnum name="roughness" val="0.03"/>
			<attnum name="roughness wavelength" val="4.0"/>
			<attnum name="dammage" val="10"/>
		</section>

		<section name="grass-aa">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.4"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.5"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="grass-aa.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="20.0" unit="m"/>
			<attnum name="texture mipmap" val="4.0"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="0.4"/>
			<attnum name="rolling resistance" val="0.01"/>

			<attnum name="roughness" val="0.05"/>
			<attnum name="roughness wavelength" val="0.5"/>
		</section>


	</section>



	<section name="Objects">

		&default-objects;

		 <section name="treeaa1">
    		<attstr name="object" val="tree-aa1.ac"/>
    		<attnum name="color" val="0xA04111"/>
    		<attstr name="orientation type" val="random"/>
    		<attnum name="delta height" val="4.0"/>
    		<attnum name="delta vert" val="10.0"/>
  		</section>

		<section name="treeaa2">
    		<attstr name="object" val="tree-aa2.ac"/>
    		<attnum name="color" val="0xAA4111"/>
    		<attstr name="orientation type" val="random"/>
    		<attnum name="delta height" val="4.0"/>
    		<attnum name="delta vert" val="10.0"/>
  		</section>

		<section name="treeaa3">
    		<attstr name="object" val="tree-aa3.ac"/>
    		<attnum name="color" val="0xAAF111"/>
    		<attstr name="orientation type" val="random"/>
    		<attnum name="delta height" val="4.0"/>
    		<attnum name="delta vert" val="10.0"/>
  		</section>

		<section name="tribune1">
    		<attstr name="object" val="tri1.ac"/>
  			<attnum name="color" val="0x00008F"/>
    		<attstr name="orientation type" val="standard"/>
    		<attnum name="orientation" val="-20" unit="deg"/>
			<!--attnum name="color" val="0xAAF111"/>
    		<attstr name="orientation type" val="random"/>
    		<attnum name="delta height" val="4.0"/>
    		<attnum name="delta vert" val="10.0"/-->
  		</section>

		<section name="tribune2">
    		<attstr name="object" val="tri2.ac"/>
  			<attnum name="color" val="0x000087"/>
    		<attstr name="orientation type" val="standard"/>
    		<attnum name="orientation" val="0" unit="deg"/>
			<!--attnum name="color" val="0xAAF111"/>
    		<attstr name="orientation type" val="random"/>
    		<attnum name="delta height" val="4.0"/>
    		<attnum name="delta vert" val="10.0"/-->
  		</section>

	</section>  <!-- Objects -->

</params>
