<?xml version="1.0" encoding="UTF-8"?>
<!--
  The setup that TORCS's SCR server robot (scr_server, from the SCR championship's patch for
  TORCS 1.3.7) races car1-trb1 with: its `0/default.xml`, which TORCS reads over the car's own
  file. Every SCR client, the paper's included, drives the car with these values. Only the
  settings pirl's car model reads, or that differ from the car file, are carried here; units as
  in TORCS's files. The SCR patch is free software under the GNU GPL, version 2 or later.
-->
<params name="car1-trb1" type="template">
  <section name="Car">
    <attnum name="initial fuel" unit="l" min="1.0" max="94.0" val="94.0"/>
  </section>
  <section name="Front Wing">
    <attnum name="angle" unit="deg" min="0" max="12" val="6"/>
  </section>
  <section name="Rear Wing">
    <attnum name="angle" unit="deg" min="0" max="18" val="14"/>
  </section>
  <section name="Gearbox">
    <section name="gears">
      <section name="r"><attnum name="ratio" min="-3" max="0" val="-2.0"/></section>
      <section name="1"><attnum name="ratio" min="0" max="5" val="3.0"/></section>
      <section name="2"><attnum name="ratio" min="0" max="5" val="1.9"/></section>
      <section name="3"><attnum name="ratio" min="0" max="5" val="1.4"/></section>
      <section name="4"><attnum name="ratio" min="0" max="5" val="1.1"/></section>
      <section name="5"><attnum name="ratio" min="0" max="5" val="0.9"/></section>
      <section name="6"><attnum name="ratio" min="0" max="5" val="0.77"/></section>
    </section>
  </section>
  <section name="Brake System">
    <attnum name="front-rear brake repartition" min="0.3" max="0.7" val="0.54"/>
    <attnum name="max pressure" unit="kPa" min="100" max="150000" val="29000"/>
  </section>
  <section name="Front Differential">
    <attstr name="type" val="NONE"/>
  </section>
  <section name="Rear Differential">
    <attstr name="type" val="LIMITED SLIP"/>
    <attnum name="ratio" min="0" max="10" val="4.5"/>
  </section>
  <section name="Front Right Wheel">
    <attnum name="ride height" unit="mm" min="100" max="300" val="100"/>
    <attnum name="toe" unit="deg" min="-5" max="5" val="0"/>
    <attnum name="camber" unit="deg" min="-5" max="-3" val="-4"/>
  </section>
  <section name="Front Left Wheel">
    <attnum name="ride height" unit="mm" min="100" max="300" val="100"/>
    <attnum name="toe" unit="deg" min="-5" max="5" val="0"/>
    <attnum name="camber" unit="deg" min="-5" max="-3" val="-4"/>
  </section>
  <section name="Rear Right Wheel">
    <attnum name="ride height" unit="mm" min="100" max="300" val="105"/>
    <attnum name="toe" unit="deg" val="0"/>
    <attnum name="camber" unit="deg" min="-5" max="-2" val="-3"/>
  </section>
  <section name="Rear Left Wheel">
    <attnum name="ride height" unit="mm" min="100" max="300" val="105"/>
    <attnum name="toe" unit="deg" val="0"/>
    <attnum name="camber" unit="deg" min="-5" max="-2" val="-3"/>
  </section>
  <section name="Front Right Suspension">
    <attnum name="spring" unit="lbs/in" min="0" max="10000" val="5500"/>
    <attnum name="suspension course" unit="m" min="0" max="0.2" val="0.07"/>
    <attnum name="bellcrank" min="0.1" max="5" val="0.9"/>
    <attnum name="packers" unit="mm" min="0" max="50" val="10"/>
    <attnum name="slow bump" unit="lbs/in/s" min="0" max="1000" val="500"/>
    <attnum name="slow rebound" unit="lbs/in/s" min="0" max="1000" val="300"/>
    <attnum name="fast bump" unit="lbs/in/s" min="0" max="1000" val="60"/>
    <attnum name="fast rebound" unit="lbs/in/s" min="0" max="1000" val="60"/>
  </section>
  <section name="Front Left Suspension">
    <attnum name="spring" unit="lbs/in" min="0" max="10000" val="5500"/>
    <attnum name="suspension course" unit="m" min="0" max="0.2" val="0.07"/>
    <attnum name="bellcrank" min="0.1" max="5" val="0.9"/>
    <attnum name="packers" unit="mm" min="0" max="50" val="10"/>
    <attnum name="slow bump" unit="lbs/in/s" min="0" max="1000" val="500"/>
    <attnum name="slow rebound" unit="lbs/in/s" min="0" max="1000" val="300"/>
    <attnum name="fast bump" unit="lbs/in/s" min="0" max="1000" val="60"/>
    <attnum name="fast rebound" unit="lbs/in/s" min="0" max="1000" val="60"/>
  </section>
  <section name="Rear Right Suspension">
    <attnum name="spring" unit="lbs/in" min="0" max="10000" val="5500"/>
    <attnum name="suspension course" unit="m" min="0" max="0.2" val="0.13"/>
    <attnum name="bellcrank" min="0.1" max="5" val="1.1"/>
    <attnum name="packers" unit="mm" min="0" max="50" val="0"/>
    <attnum name="slow bump" unit="lbs/in/s" min="0" max="1000" val="400"/>
    <attnum name="slow rebound" unit="lbs/in/s" min="0" max="1000" val="500"/>
    <attnum name="fast bump" unit="lbs/in/s" min="0" max="1000" val="60"/>
    <attnum name="fast rebound" unit="lbs/in/s" min="0" max="1000" val="60"/>
  </section>
  <section name="Rear Left Suspension">
    <attnum name="spring" unit="lbs/in" min="0" max="10000" val="5500"/>
    <attnum name="suspension course" unit="m" min="0" max="0.2" val="0.13"/>
    <attnum name="bellcrank" min="0.1" max="5" val="1.1"/>
    <attnum name="packers" unit="mm" min="0" max="50" val="0"/>
    <attnum name="slow bump" unit="lbs/in/s" min="0" max="1000" val="400"/>
    <attnum name="slow rebound" unit="lbs/in/s" min="0" max="1000" val="500"/>
    <attnum name="fast bump" unit="lbs/in/s" min="0" max="1000" val="60"/>
    <attnum name="fast rebound" unit="lbs/in/s" min="0" max="1000" val="60"/>
  </section>
  <section name="Front Right Brake">
    <attnum name="disk diameter" unit="mm" min="100" max="380" val="380"/>
    <attnum name="piston area" unit="cm2" val="50"/>
    <attnum name="mu" val="0.4"/>
  </section>
  <section name="Rear Right Brake">
    <attnum name="disk diameter" unit="mm" min="100" max="380" val="330"/>
    <attnum name="piston area" unit="cm2" val="25"/>
    <attnum name="mu" val="0.4"/>
  </section>
</params>
