<?xml version="1.0" encoding="UTF-8"?>
<!-- 
    file                 : surfaces.xml
    created              : Tue Aug 31 22:28:53 CEST 1999
    copyright            : (C) 1999 by Eric Espie                         
    email                : torcs@free.fr   
    version              : $Id: surfaces.xml,v 1.20 2004/01/18 16:04:45 torcs Exp $                                  
-->

<!--    This program is free software; you can redistribute it and/or modify  -->
<!--    it under the terms of the GNU General Public License as published by  -->
<!--    the Free Software Foundation; either version 2 of the License, or     -->
<!--    (at your option) any later version.                                   -->

<!-- General Parameters for Tracks -->
<!-- File included in track definitions -->


      <section name="asphalt-lines">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-l_nmm.rgb"/>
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

      <section name="asphalt-l-left">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-left_nmm.rgb"/>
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

      <section name="asphalt-l-right">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-right_nmm.rgb"/>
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

      <section name="asphalt-l-both">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-both_nmm.rgb"/>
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

      <section name="asphalt-pits">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-p_nmm.rgb"/>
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

      <section name="asphalt">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt_nmm.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="15.0001" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>
	<attstr name="texture start on boundary" val="yes"/>
	<attstr name="texture link with previous" val="yes"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.2"/>
	<attnum name="rolling resistance" val="0.001"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="concrete2">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.3"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.4"/>
	<attstr name="texture name" val="tr-concrete_nmm.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="15.0001" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val="bump-as.rgb"/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.0"/>
	<attnum name="rolling resistance" val="0.002"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="concrete">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.3"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.4"/>
	<attstr name="texture name" val="tr-concrete_nmm.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="15.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val="bump-as.rgb"/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.8"/>
	<attnum name="rolling resistance" val="0.0035"/>

	<attnum name="roughness" unit="mm" val="1.0"/>
	<attnum name="roughness wavelength" unit="cm" val="5.0"/>
      </section>

      <section name="concrete3">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.3"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.4"/>
	<attstr name="texture name" val="tr-concrete_nmm.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="15.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val="bump-as.rgb"/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.7"/>
	<attnum name="rolling resistance" val="0.003"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="concrete4">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.3"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.4"/>
	<attstr name="texture name" val="tr-concrete4.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="15.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val="bump-as.rgb"/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.1"/>
	<attnum name="rolling resistance" val="0.0015"/>

	<attnum name="roughness" unit="mm" val="0.5"/>
	<attnum name="roughness wavelength" unit="cm" val="1.0"/>
      </section>

      <section name="b-concrete4-concrete-l1">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-concrete4-concrete-l1.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="1.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.9"/>
	<attnum name="rolling resistance" val="0.002"/>

	<attnum name="roughness" unit="mm" val="0.8"/>
	<attnum name="roughness wavelength" unit="cm" val="5.0"/>
      </section>

      <section name="b-concrete4-concrete-l1p">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-concrete4-concrete-l1p.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="1.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.9"/>
	<attnum name="rolling resistance" val="0.002"/>

	<attnum name="roughness" unit="mm" val="0.8"/>
	<attnum name="roughness wavelength" unit="cm" val="5.0"/>
      </section>

      <section name="concrete-pits">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-concrete-pit.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attstr name="texture link with previous" val="yes"/>
	<attstr name="texture start on boundary" val="yes"/>
	<attnum name="texture size" val="15.0001" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.1"/>
	<attnum name="rolling resistance" val="0.05"/>

	<attnum name="roughness" unit="mm" val="0.8"/>
	<attnum name="roughness wavelength" unit="cm" val="5.0"/>
      </section>

      <section name="grass">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-grass.rgb"/>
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

      <section name="sand">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.1"/>
	<attstr name="texture name" val="tr-sand.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="20.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.6"/>
	<attnum name="rolling resistance" val="0.1"/>

	<attnum name="roughness" val="0.03"/>
	<attnum name="roughness wavelength" val="4.0"/>
      </section>

      <section name="dirt">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.1"/>
	<attstr name="texture name" val="tr-dirt.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="20.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.9"/>
	<attnum name="rolling resistance" val="0.006"/>

	<attnum name="roughness" val="0.02"/>
	<attnum name="roughness wavelength" val="4.0"/>
      </section>

      <section name="dirt-b">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.1"/>
	<attstr name="texture name" val="tr-dirtb.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="20.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.8"/>
	<attnum name="rolling resistance" val="0.006"/>

	<attnum name="roughness" val="0.04"/>
	<attnum name="roughness wavelength" val="8.0"/>
      </section>

      <section name="barrier">
	<attnum name="color R1" val="1.0"/>
	<attnum name="color G1" val="0.0"/>
	<attnum name="color B1" val="0.0"/>
	<attnum name="color R2" val="1.0"/>
	<attnum name="color G2" val="1.0"/>
	<attnum name="color B2" val="1.0"/>
	<attstr name="texture name" val="tr-barrier.rgb"/>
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

      <section name="barrier2">
	<attnum name="color R1" val="1.0"/>
	<attnum name="color G1" val="0.0"/>
	<attnum name="color B1" val="0.0"/>
	<attnum name="color R2" val="1.0"/>
	<attnum name="color G2" val="1.0"/>
	<attnum name="color B2" val="1.0"/>
	<attstr name="texture name" val="tr-bar.rgb"/>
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

      <section name="barrier-turn">
	<attnum name="color R1" val="1.0"/>
	<attnum name="color G1" val="0.0"/>
	<attnum name="color B1" val="0.0"/>
	<attnum name="color R2" val="1.0"/>
	<attnum name="color G2" val="1.0"/>
	<attnum name="color B2" val="1.0"/>
	<attstr name="texture name" val="tr-bar-turn1.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="10.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.4"/>

	<attnum name="roughness" val="0.03"/>
	<attnum name="roughness wavelength" val="4.0"/>
	<attnum name="dammage" val="10"/>
      </section>

      <section name="barrier-grille">
	<attnum name="color R1" val="1.0"/>
	<attnum name="color G1" val="0.0"/>
	<attnum name="color B1" val="0.0"/>
	<attnum name="color R2" val="1.0"/>
	<attnum name="color G2" val="1.0"/>
	<attnum name="color B2" val="1.0"/>
	<attstr name="texture name" val="tr-bar-gr.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="10.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.4"/>

	<attnum name="roughness" val="0.03"/>
	<attnum name="roughness wavelength" val="4.0"/>
	<attnum name="dammage" val="10"/>
      </section>

      <section name="asphalt2-lines">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-l_nmm.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="50.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val="bump-as.rgb"/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.4"/>
	<attnum name="rolling resistance" val="0.0012"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="asphalt2-l-left">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-left_nmm.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="50.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.4"/>
	<attnum name="rolling resistance" val="0.0012"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="asphalt2-l-right">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-right_nmm.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="50.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.4"/>
	<attnum name="rolling resistance" val="0.0012"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="asphalt2-l-both">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-both_nmm.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="50.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.4"/>
	<attnum name="rolling resistance" val="0.0012"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="curb-5cm-r">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-curb-r.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="2.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.4"/>
	<attnum name="rolling resistance" val="0.0025"/>

	<attnum name="roughness" val="0.05"/>
	<attnum name="roughness wavelength" val="0.3"/>
      </section>

      <section name="curb-5cm-l">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-curb-l.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="2.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.4"/>
	<attnum name="rolling resistance" val="0.0025"/>

	<attnum name="roughness" val="0.05"/>
	<attnum name="roughness wavelength" val="0.3"/>
      </section>

      <section name="curb-l">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-curb-l.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="2.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.4"/>
	<attnum name="rolling resistance" val="0.0025"/>

	<attnum name="roughness" val="0.005"/>
	<attnum name="roughness wavelength" val="0.3"/>
      </section>

      <section name="wall">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-wall_nmm.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="3.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.05"/>
      </section>


      <section name="wall2">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-stone-wall2.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="3.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.1"/>
      </section>

      <section name="tire-wall">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-tirewall.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="2.0" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.0"/>
	<attnum name="rebound"            val="0.1"/>
	<attnum name="dammage"            val="1.0"/>
      </section>

      <section name="grass5">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-grass5.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.4"/>
	<attnum name="rolling resistance" val="0.01"/>

	<attnum name="roughness" val="0.05"/>
	<attnum name="roughness wavelength" val="0.5"/>
      </section>

      <section name="grass3">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-grass3.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture randomness" val="0.5" unit="m"/>

	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.4"/>
	<attnum name="rolling resistance" val="0.01"/>

	<attnum name="roughness" val="0.05"/>
	<attnum name="roughness wavelength" val="0.5"/>
      </section>

      <section name="tar-grass3-l">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-grass-r.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.0"/>
	<attnum name="rolling resistance" val="0.005"/>

	<attnum name="roughness" val="0.01"/>
	<attnum name="roughness wavelength" val="0.2"/>
      </section>

      <section name="tar-grass3-r">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-grass-r.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.0"/>
	<attnum name="rolling resistance" val="0.005"/>

	<attnum name="roughness" val="0.01"/>
	<attnum name="roughness wavelength" val="0.2"/>
      </section>

      <section name="tar-sand">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-sand.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.0"/>
	<attnum name="rolling resistance" val="0.01"/>

	<attnum name="roughness" val="0.01"/>
	<attnum name="roughness wavelength" val="0.2"/>
      </section>


      <section name="asphalt2">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt_nmm.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="15.0001" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>
	<attstr name="texture start on boundary" val="yes"/>
	<attstr name="texture link with previous" val="yes"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.25"/>
	<attnum name="rolling resistance" val="0.001"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="road1">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-road1.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="30.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.1"/>
	<attnum name="rolling resistance" val="0.002"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="road1-pits">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-road1-pit.rgb"/>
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

      <section name="road1-asphalt">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-road1-asphalt.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="30.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.1"/>
	<attnum name="rolling resistance" val="0.001"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="asphalt-road1">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-asphalt-road1.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="31.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.1"/>
	<attnum name="rolling resistance" val="0.001"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="b-road1">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-road1.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.0"/>
	<attnum name="rolling resistance" val="0.002"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="b-road1-l2">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-road1-l2.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="30.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.8"/>
	<attnum name="rolling resistance" val="0.002"/>

	<attnum name="roughness" val="0.005"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="b-road1-l2p">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-road1-l2p.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="30.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.8"/>
	<attnum name="rolling resistance" val="0.002"/>

	<attnum name="roughness" val="0.005"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="grass6">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-grass6.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.4"/>
	<attnum name="rolling resistance" val="0.015"/>

	<attnum name="roughness" val="0.05"/>
	<attnum name="roughness wavelength" val="0.8"/>
      </section>

      <section name="b-road1-grass6">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-road1-grass6.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.7"/>
	<attnum name="rolling resistance" val="0.005"/>

	<attnum name="roughness" val="0.02"/>
	<attnum name="roughness wavelength" val="1.5"/>
      </section>

      <section name="b-road1-grass6-l2">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-road1-grass6-l2.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.7"/>
	<attnum name="rolling resistance" val="0.005"/>

	<attnum name="roughness" val="0.03"/>
	<attnum name="roughness wavelength" val="1.5"/>
      </section>



      <section name="b-road1-gravel-l2">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-road1-gravel-l2.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.7"/>
	<attnum name="rolling resistance" val="0.05"/>

	<attnum name="roughness" val="0.01"/>
	<attnum name="roughness wavelength" val="0.3"/>
      </section>

      <section name="gravel">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.1"/>
	<attstr name="texture name" val="tr-gravel.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.6"/>
	<attnum name="rolling resistance" val="0.15"/>

	<attnum name="roughness" val="0.03"/>
	<attnum name="roughness wavelength" val="0.1"/>
      </section>

      <section name="sand3">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.1"/>
	<attstr name="texture name" val="tr-sand3.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.6"/>
	<attnum name="rolling resistance" val="0.12"/>

	<attnum name="roughness" val="0.03"/>
	<attnum name="roughness wavelength" val="4.0"/>
      </section>

      <section name="b-road1-sand3">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.1"/>
	<attstr name="texture name" val="tr-b-road1-sand3.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.9"/>
	<attnum name="rolling resistance" val="0.01"/>

	<attnum name="roughness" val="0.01"/>
	<attnum name="roughness wavelength" val="4.0"/>
      </section>

      <section name="b-road1-sand3-l2">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.1"/>
	<attstr name="texture name" val="tr-b-road1-sand3-l2.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.8"/>
	<attnum name="rolling resistance" val="0.01"/>

	<attnum name="roughness" val="0.02"/>
	<attnum name="roughness wavelength" val="4.0"/>
      </section>

      <section name="grass7">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-grass7.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="continuous"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.4"/>
	<attnum name="rolling resistance" val="0.015"/>

	<attnum name="roughness" val="0.05"/>
	<attnum name="roughness wavelength" val="0.5"/>
      </section>

      <section name="b-asphalt">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-asphalt.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="15.0001" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>
	<attstr name="texture start on boundary" val="yes"/>
	<attstr name="texture link with previous" val="yes"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.2"/>
	<attnum name="rolling resistance" val="0.001"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="b-asphalt-l1">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-asphalt-l1.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="15.0001" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>
	<attstr name="texture start on boundary" val="yes"/>
	<attstr name="texture link with previous" val="yes"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.2"/>
	<attnum name="rolling resistance" val="0.001"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="b-asphalt-l1p">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.1"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.2"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-asphalt-l1p.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="15.0001" unit="m"/>
	<attnum name="texture mipmap" val="0.0" unit="m"/>
	<attstr name="texture start on boundary" val="yes"/>
	<attstr name="texture link with previous" val="yes"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.2"/>
	<attnum name="rolling resistance" val="0.001"/>

	<attnum name="roughness" val="0"/>
	<attnum name="roughness wavelength" val="1.0"/>
      </section>

      <section name="b-asphalt-grass7">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-asphalt-grass7.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.8"/>
	<attnum name="rolling resistance" val="0.005"/>

	<attnum name="roughness" val="0.03"/>
	<attnum name="roughness wavelength" val="1.5"/>
      </section>

      <section name="b-asphalt-grass7-l1">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-asphalt-grass7-l1.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.8"/>
	<attnum name="rolling resistance" val="0.005"/>

	<attnum name="roughness" val="0.03"/>
	<attnum name="roughness wavelength" val="1.5"/>
      </section>

      <section name="b-asphalt-grass6">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-asphalt-grass6.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.8"/>
	<attnum name="rolling resistance" val="0.005"/>

	<attnum name="roughness" val="0.03"/>
	<attnum name="roughness wavelength" val="1.5"/>
      </section>

      <section name="b-asphalt-grass6-l1">
	<attnum name="color R1" val="0.1"/>
	<attnum name="color G1" val="0.4"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.2"/>
	<attnum name="color G2" val="0.5"/>
	<attnum name="color B2" val="0.2"/>
	<attstr name="texture name" val="tr-b-asphalt-grass6-l1.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="0.8"/>
	<attnum name="rolling resistance" val="0.005"/>

	<attnum name="roughness" val="0.03"/>
	<attnum name="roughness wavelength" val="1.5"/>
      </section>

      <section name="b-asphalt-sand3">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.1"/>
	<attstr name="texture name" val="tr-b-asphalt-sand3.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.0"/>
	<attnum name="rolling resistance" val="0.01"/>

	<attnum name="roughness" val="0.01"/>
	<attnum name="roughness wavelength" val="4.0"/>
      </section>

      <section name="b-asphalt-sand3-l1">
	<attnum name="color R1" val="0.3"/>
	<attnum name="color G1" val="0.3"/>
	<attnum name="color B1" val="0.1"/>
	<attnum name="color R2" val="0.4"/>
	<attnum name="color G2" val="0.4"/>
	<attnum name="color B2" val="0.1"/>
	<attstr name="texture name" val="tr-b-asphalt-sand3-l1.rgb"/>
	<attstr name="texture type" in="discrete, continuous" val="discrete"/>
	<attnum name="texture size" val="5.0" unit="m"/>
	<attnum name="texture mipmap" val="4.0"/>

	<attstr name="bump name" val=""/>
	<attnum name="bump size" val="2.0" unit="m"/>

	<attnum name="friction"           val="1.0"/>
	<attnum name="rolling resistance" val="0.01"/>

	<attnum name="roughness" val="0.01"/>
	<attnum name="roughness wavelength" val="4.0"/>
      </section>
