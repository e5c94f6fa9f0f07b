<?xml version="1.0" encoding="UTF-8"?>
<!--
    file                 : g-track-1.xml
    created              : Sun Mar 19 00:18:38 CET 2000
    copyright            : (C) 2000-2005 C. Guionneau, Bernhard Wymann
    email                : torcs@free.fr
    version              : $Id: g-track-1.xml,v 1.10.2.1 2012/09/05 18:02:07 berniw Exp $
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

<params name="CG SPEEDWAY" type="param" mode="mw">

	<section name="Header">
		<attstr name="name"              val="CG Speedway number 1"/>
		<attstr name="category"    	     val="road"/>
		<attnum name="version"           val="4"/>
		<attstr name="author"            val="CG, B. Wymann"/>
		<attstr name="description"       val="Quite fast paced track"/>
	</section>

	<section name="Graphic">
		<attstr name="3d description" val="g-track-1.acc"/>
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
		<attnum name="light position y" val="-10000"/>
		<attnum name="light position z" val="10000"/>

		<section name="Terrain Generation">
			<attnum name="track step" unit="m" val="60"/>
			<attnum name="border margin" unit="m" val="200"/>
			<attnum name="border step" unit="m" val="90"/>
			<attnum name="border height" unit="m" val="20"/>
			<attnum name="maximum altitude" val="40"/>
			<attnum name="minimum altitude" val="0"/>
			<attnum name="group size" val="300"/>
			<attstr name="surface" val="landscape1"/>

			<attstr name="elevation map" val="elevation-map.png"/>

			<section name="Object Maps">
				<section name="map 1">
					<attstr name="object map" val="object-map.png"/>
				</section>
			</section>

		</section>

		<section name="Turn Marks">
			<attnum name="width" val="1.0" unit="m"/>
			<attnum name="height" val="1.0" unit="m"/>
			<attnum name="vertical space" val="0" unit="m"/>
			<attnum name="horizontal space" val="0.5" unit="m"/>
		</section>

	</section>


	<section name="Main Track">

		<attnum name="width"   val="15.0"/>
		<attstr name="surface" val="asphalt-g1"/>
		<attnum name="profil steps length" val="15" unit="m"/>
		<attnum name="raceline widthscale" val="1.5"/>
		<attnum name="raceline int" val="3"/>
		<attnum name="raceline ext" val="3"/>		

		<section name="Left Side">
			<attnum name="width" val="6.0" unit="m"/>
			<attstr name="surface" val="asphalt-g1-left"/>
			<attstr name="banking type" in="level,tangent" val="tangent"/>
		</section>

		<section name="Right Side">
			<attnum name="width" val="6.0" unit="m"/>
			<attstr name="surface" val="asphalt-g1-right"/>
			<attstr name="banking type" in="level,tangent" val="tangent"/>
		</section>

		<section name="Right Barrier">
			<attstr name="style" val="wall"/>
			<attnum name="height" val="0.9"/>
			<attnum name="width" val="0.4"/>
			<attstr name="surface" val="wall-g1-2"/>
		</section>

		<section name="Left Barrier">
			<attstr name="style" val="wall"/>
			<attnum name="height" val="0.9"/>
			<attnum name="width" val="0.4"/>
			<attstr name="surface" val="wall-g1-2"/>
		</section>

		<section name="Pits">
			<attstr name="side"   val="right"/>
			<attstr name="entry"  val="segment line5"/>
			<attstr name="start"  val="segment line6b"/>
			<attstr name="end"    val="segment line6c"/>
			<attstr name="exit"   val="segment line5b"/>
			<attnum name="length" val="15" unit="m"/>
			<attnum name="width"  val="5" unit="m"/>
		</section>  <!-- PITS -->



		<section name="Track Segments">
			<!-- first segment -->

			<section name="start lane 1">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="15"/>
				<attstr name="surface" val="asphalt-g1-patch-end"/>

				<section name="Right Side">
					<attstr name="surface" val="asphalt-g1-right-start"/>
				</section>
			</section>


			<section name="start lane 2">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="134.9929"/>
				<attstr name="surface" val="asphalt-g1"/>

				<section name="Right Side">
					<attstr name="surface" val="asphalt-g1-right"/>
				</section>

			</section>


			<section name="segment line1">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="187.715"/>
				<attnum name="z end" val="1.0" unit="m"/>
				<attnum name="banking end" val="-10" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="18"/>
			</section>


			<section name="segment line1 b">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="15"/>
				<attnum name="z end" val="1.0" unit="m"/>
				<attnum name="banking end" val="-10" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="2"/>
				<attstr name="surface" val="asphalt-g1-patch-start"/>
			</section>


			<section name="turn 1">
				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="100"/>
				<attnum name="arc" unit="deg" val="30"/>
				<attnum name="z end" val="1.5" unit="m"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="8"/>
				<attnum name="banking end" val="-10" unit="deg"/>
				<attstr name="surface" val="asphalt-g1-patch"/>

				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.9"/>
					<attnum name="width" val="0.4"/>
					<attstr name="surface" val="wall-g1-1"/>
				</section>

			</section>



			<section name="segment line1b">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="20"/>
				<attnum name="z end" val="1.5" unit="m"/>
				<attnum name="banking end" val="-10" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="4"/>
			</section>


			<section name="turn 1b">
				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="100"/>
				<attnum name="arc" unit="deg" val="90"/>
				<attnum name="z end" val="1.5" unit="m"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="25"/>
				<attnum name="banking end" val="0" unit="deg"/>
			</section>


			<section name="segment line2">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="10"/>
				<attnum name="banking end" val="0" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="2"/>
				<attstr name="surface" val="asphalt-g1-patch-end"/>

				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.9"/>
					<attnum name="width" val="0.4"/>
					<attstr name="surface" val="wall-g1-2"/>
				</section>

			</section>


			<section name="turn 3">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="200"/>
				<attnum name="arc" unit="deg" val="90"/>
				<attnum name="banking end" val="3" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="30"/>
				<attstr name="surface" val="asphalt-g1"/>

				<section name="Left Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.9"/>
					<attnum name="width" val="0.4"/>
					<attstr name="surface" val="wall-g1-1"/>
				</section>

			</section>


			<section name="segment line3">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="25"/>
				<attnum name="z end" val="1.5" unit="m"/>
				<attnum name="banking end" val="0" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="5"/>

				<section name="Left Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.9"/>
					<attnum name="width" val="0.4"/>
					<attstr name="surface" val="wall-g1-2"/>
				</section>


			</section>


			<section name="turn 3b">
				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="60"/>
				<attnum name="arc" unit="deg" val="90"/>
				<attnum name="banking end" val="3" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="20"/>

				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.9"/>
					<attnum name="width" val="0.4"/>
					<attstr name="surface" val="wall-g1-1"/>
				</section>

			</section>


			<section name="segment line4">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="50"/>
				<attnum name="z end" val="2" unit="m"/>
				<attnum name="banking end" val="0" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="10"/>
			</section>


			<section name="turn 4">
				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="60"/>
				<attnum name="arc" unit="deg" val="125.676055"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="25"/>

				<section name="Right Side">
					<attnum name="end width" val="15.0"/>
				</section>

			</section>


			<section name="turn 4 b">
				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="60"/>
				<attnum name="arc" unit="deg" val="14.323944"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="3"/>

				<section name="Right Side">
					<attnum name="end width" val="15.0"/>
					<attstr name="surface" val="asphalt-g1-right-end"/>
				</section>

			</section>


			<section name="segment line5">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="50"/>
				<attnum name="z end" val="1.5" unit="m"/>
				<attnum name="banking end" val="5" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="10"/>
				<attstr name="surface" val="asphalt-g1-pitentry"/>

				<section name="Right Side">
					<attstr name="surface" val="asphalt-g1-pitentry-side"/>
				</section>

				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.9"/>
					<attnum name="width" val="0.4"/>
					<attstr name="surface" val="wall-g1-2"/>
				</section>

			</section>


			<section name="turn 4b">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="80"/>
				<attnum name="arc" unit="deg" val="40"/>
				<attnum name="z end" val="1.0" unit="m"/>
				<attnum name="banking end" val="5" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="10"/>

			</section>


			<section name="segment line6a">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="58.8"/>
				<attnum name="z end" val="0.0" unit="m"/>
				<attnum name="banking end" val="0" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="10"/>
			</section>


			<section name="segment line6b">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="150"/>
				<attnum name="z end" val="8.0" unit="m"/>
				<attnum name="banking end" val="0" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="20"/>
				<attstr name="surface" val="asphalt-g1"/>

				<section name="Right Side">
					<attstr name="surface" val="asphalt-g1-pit"/>
				</section>
			</section>


			<section name="segment line6c">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="150"/>
				<attnum name="z end" val="0.0" unit="m"/>
				<attnum name="profil steps" val="20"/>
			</section>


			<section name="segment line6c-2">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="50"/>
				<attnum name="z end" val="0.0" unit="m"/>
				<attnum name="profil steps" val="10"/>
				<attstr name="surface" val="asphalt-g1-pitentry"/>

				<section name="Right Side">
					<attstr name="surface" val="asphalt-g1-pitentry-side"/>
				</section>
			</section>


			<section name="turn 2">
				<attstr name="type" val="rgt"/>
				<attnum name="radius" unit="m" val="100"/>
				<attnum name="arc" unit="deg" val="10"/>
				<attnum name="z end" val="0.0" unit="m"/>
				<attnum name="banking end" val="0" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="4"/>
			</section>


			<section name="segment line5a">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="105"/>
				<attnum name="banking end" val="-10" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="17"/>
			</section>


			<section name="segment line5b">
				<attstr name="type" val="str"/>
				<attnum name="lg" unit="m" val="15"/>
				<attnum name="banking end" val="-10" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="2"/>
				<attstr name="surface" val="asphalt-g1-patch-start"/>
			</section>


			<section name="turn 2b">
				<attstr name="type" val="lft"/>
				<attnum name="radius" unit="m" val="70.01211"/>
				<attnum name="arc" unit="deg" val="150"/>
				<attnum name="z end" val="0.0" unit="m"/>
				<attnum name="banking end" val="0" unit="deg"/>
				<attstr name="profil" in="linear,spline" val="spline"/>
				<attnum name="profil steps" val="35"/>
				<attstr name="surface" val="asphalt-g1-patch"/>

				<section name="Right Side">
					<attnum name="start width" val="15.0"/>
					<attnum name="end width" val="6.0"/>
				</section>

				<section name="Right Barrier">
					<attstr name="style" val="wall"/>
					<attnum name="height" val="0.9"/>
					<attnum name="width" val="0.4"/>
					<attstr name="surface" val="wall-g1-1"/>
				</section>

			</section>

		</section>
	</section>

	<section name="Cameras">

		<section name="cam0">
			<!-- Camera's position relative to a segment -->
			<attstr name="segment"   val="turn 1"/>
			<attnum name="to right"  val="-6.0"/>
			<attnum name="to start"  val="0"/>
			<attnum name="height"    val="3"/>
			<!-- Camera field of view, indicates the first and last segment viewed -->
			<attstr name="fov start" val="start lane"/>
			<attstr name="fov end"   val="segment line1b"/>
		</section>


		<section name="cam1">
			<!-- Camera's position relative to a segment -->
			<attstr name="segment"   val="turn 1b"/>
			<attnum name="to right"  val="-6.0"/>
			<attnum name="to start"  val="45" unit="deg"/>
			<attnum name="height"    val="2"/>
			<!-- Camera field of view, indicates the first and last segment viewed -->
			<attstr name="fov start" val="segment line1b"/>
			<attstr name="fov end"   val="turn 3"/>
		</section>


		<section name="cam2">
			<!-- Camera's position relative to a segment -->
			<attstr name="segment"   val="turn 3"/>
			<attnum name="to right"  val="21.0"/>
			<attnum name="to start"  val="45" unit="deg"/>
			<attnum name="height"    val="5"/>
			<!-- Camera field of view, indicates the first and last segment viewed -->
			<attstr name="fov start" val="turn 3"/>
			<attstr name="fov end"   val="turn 3b"/>
		</section>


		<section name="cam3">
			<!-- Camera's position relative to a segment -->
			<attstr name="segment"   val="segment line4"/>
			<attnum name="to right"  val="-6.0"/>
			<attnum name="to start"  val="0"/>
			<attnum name="height"    val="4.5"/>
			<!-- Camera field of view, indicates the first and last segment viewed -->
			<attstr name="fov start" val="turn 3b"/>
			<attstr name="fov end"   val="turn 4"/>
		</section>


		<section name="cam4">
			<!-- Camera's position relative to a segment -->
			<attstr name="segment"   val="segment line5"/>
			<attnum name="to right"  val="-17.0"/>
			<attnum name="to start"  val="-10"/>
			<attnum name="height"    val="8"/>
			<!-- Camera field of view, indicates the first and last segment viewed -->
			<attstr name="fov start" val="turn 4"/>
			<attstr name="fov end"   val="segment line6a"/>
		</section>


		<!--section name="cam5">
			<attstr name="segment"   val="turn 2"/>
			<attnum name="to right"  val="20.0"/>
			<attnum name="to start"  val="0"/>
			<attnum name="height"    val="1"/>
			<attstr name="fov start" val="segment line6c"/>
			<attstr name="fov end"   val="turn 2"/>
		</section-->


		<section name="cam5">
			<attstr name="segment"   val="segment line6c"/>
			<attnum name="to right"  val="21.0"/>
			<attnum name="to start"  val="0"/>
			<attnum name="height"    val="3"/>
			<attstr name="fov start" val="segment line6a"/>
			<attstr name="fov end"   val="segment line5a"/>
		</section>


		<section name="cam6">
			<!-- Camera's position relative to a segment -->
			<attstr name="segment"   val="turn 2b"/>
			<attnum name="to right"  val="-15.0"/>
			<attnum name="to start"  val="40" unit="deg"/>
			<attnum name="height"    val="3"/>
			<!-- Camera field of view, indicates the first and last segment viewed -->
			<attstr name="fov start" val="segment line5a"/>
			<attstr name="fov end"   val="start lane"/>
		</section>

	</section>



	<section name="Surfaces">
		&default-surfaces;

		<section name="asphalt-g1">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-1_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attstr name="raceline name" val="raceline.png"/> 
			<attnum name="friction"           val="1.15"/>
			<attnum name="rolling resistance" val="0.02"/>
			<attnum name="roughness" val="0.01"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>


		<section name="asphalt-g1-left">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-sidel_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attnum name="friction"           val="0.8"/>
			<attnum name="rolling resistance" val="0.02"/>
			<attnum name="roughness" val="0.03"/>
			<attnum name="roughness wavelength" val="0.5"/>
		</section>


		<section name="asphalt-g1-right-start">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-sidel-start_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>

			<attnum name="friction"           val="0.7"/>
			<attnum name="rolling resistance" val="0.02"/>
			<attnum name="roughness" val="0.03"/>
			<attnum name="roughness wavelength" val="0.5"/>
		</section>


		<section name="asphalt-g1-right-end">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-sidel-end_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>

			<attnum name="friction"           val="0.7"/>
			<attnum name="rolling resistance" val="0.02"/>
			<attnum name="roughness" val="0.03"/>
			<attnum name="roughness wavelength" val="0.5"/>
		</section>


		<section name="asphalt-g1-right">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-sidel_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attnum name="friction"           val="0.7"/>
			<attnum name="rolling resistance" val="0.02"/>
			<attnum name="roughness" val="0.03"/>
			<attnum name="roughness wavelength" val="0.5"/>
		</section>


		<section name="asphalt-g1-pitentry">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-pitentry_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attnum name="friction"           val="1.15"/>
			<attnum name="rolling resistance" val="0.02"/>
			<attnum name="roughness" val="0.01"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>


		<section name="asphalt-g1-pitentry-side">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-pitentry-side_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attnum name="friction"           val="1.15"/>
			<attnum name="rolling resistance" val="0.02"/>
			<attnum name="roughness" val="0.01"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>


		<section name="asphalt-g1-pit">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-pit_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>

			<attnum name="friction"           val="1.15"/>
			<attnum name="rolling resistance" val="0.02"/>
			<attnum name="roughness" val="0.01"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>


		<section name="asphalt-g1-patch-start">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-patch-1_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.01"/>

			<attnum name="roughness" val="0.007"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>


		<section name="asphalt-g1-patch">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-patch-2_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.01"/>

			<attnum name="roughness" val="0.007"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>


		<section name="asphalt-g1-patch-end">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="asphalt-bw-g1-patch-3_n.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="discrete"/>
			<attnum name="texture size" val="15.0001" unit="m"/>
			<attnum name="texture mipmap" val="0.0" unit="m"/>
			<attstr name="texture link with previous" val="yes"/>
			<attstr name="texture start on boundary" val="yes"/>
			<attstr name="raceline name" val="raceline.png"/> 

			<attnum name="friction"           val="1.2"/>
			<attnum name="rolling resistance" val="0.01"/>

			<attnum name="roughness" val="0.007"/>
			<attnum name="roughness wavelength" val="1.0"/>
		</section>


		<section name="wall-g1-1">
			<attnum name="color R1" val="1.0"/>
			<attnum name="color G1" val="0.0"/>
			<attnum name="color B1" val="0.0"/>
			<attnum name="color R2" val="1.0"/>
			<attnum name="color G2" val="1.0"/>
			<attnum name="color B2" val="1.0"/>
			<attstr name="texture name" val="wall-green-yellow.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="6.0" unit="m"/>
			<attnum name="texture mipmap" val="4.0"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="0.0"/>

			<attnum name="roughness" val="0.03"/>
			<attnum name="roughness wavelength" val="4.0"/>
			<attnum name="dammage" val="10"/>
		</section>


		<section name="wall-g1-2">
			<attnum name="color R1" val="1.0"/>
			<attnum name="color G1" val="0.0"/>
			<attnum name="color B1" val="0.0"/>
			<attnum name="color R2" val="1.0"/>
			<attnum name="color G2" val="1.0"/>
			<attnum name="color B2" val="1.0"/>
			<attstr name="texture name" val="wall-grey.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="6.0" unit="m"/>
			<attnum name="texture mipmap" val="4.0"/>

			<attstr name="bump name" val=""/>
			<attnum name="bump size" val="2.0" unit="m"/>

			<attnum name="friction"           val="0.0"/>

			<attnum name="roughness" val="0.03"/>
			<attnum name="roughness wavelength" val="4.0"/>
			<attnum name="dammage" val="10"/>
		</section>


		<section name="landscape1">
			<attnum name="color R1" val="0.1"/>
			<attnum name="color G1" val="0.1"/>
			<attnum name="color B1" val="0.1"/>
			<attnum name="color R2" val="0.2"/>
			<attnum name="color G2" val="0.2"/>
			<attnum name="color B2" val="0.2"/>
			<attstr name="texture name" val="earth_and_grass.rgb"/>
			<attstr name="texture type" in="discrete, continuous" val="continuous"/>
			<attnum name="texture size" val="60.0" unit="m"/>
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

		<section name="tree53">
			<attstr name="object" val="tree53.ac"/>
			<attnum name="color" val="0xA04111"/>
			<attstr name="orientation type" val="random"/>
			<attnum name="delta height" val="4.0"/>
			<attnum name="delta vert" val="10.0"/>
		</section>


		<section name="bush2">
			<attstr name="object" val="bush2.ac"/>
			<attnum name="color" val="0xA00011"/>
			<attstr name="orientation type" val="random"/>
			<attnum name="delta height" val="4.0"/>
			<attnum name="delta vert" val="10.0"/>
		</section>

	</section>  <!-- Objects -->


</params>







