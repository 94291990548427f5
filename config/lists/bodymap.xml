<?xml version="1.0" encoding="UTF-8"?>
<!-- The body map (thesis 3.5.15, fig. 3.6): "where does it hurt?". Each region is an item
     over config/images/bodymap.svg; x, y, width, height are fractions (0..1) of the image.
     The patient's right is on the viewer's left. Selecting a region goes to the Yes/No
     confirmation; the say= text is what is logged and spoken. -->
<list title="Where does it hurt?" background="../images/bodymap.svg">
    <item name="Head" say="My head hurts" x="0.375" y="0.0125" width="0.25" height="0.14" next="confirm"/>
    <item name="Neck" say="My neck hurts" x="0.44" y="0.153" width="0.12" height="0.04" next="confirm"/>
    <item name="Right arm" say="My right arm hurts" x="0.18" y="0.2" width="0.15" height="0.375" next="confirm"/>
    <item name="Chest" say="My chest hurts" x="0.345" y="0.195" width="0.31" height="0.155" next="confirm"/>
    <item name="Left arm" say="My left arm hurts" x="0.67" y="0.2" width="0.15" height="0.375" next="confirm"/>
    <item name="Right hand" say="My right hand hurts" x="0.15" y="0.58" width="0.14" height="0.1" next="confirm"/>
    <item name="Stomach" say="My stomach hurts" x="0.355" y="0.355" width="0.29" height="0.13" next="confirm"/>
    <item name="Left hand" say="My left hand hurts" x="0.71" y="0.58" width="0.14" height="0.1" next="confirm"/>
    <item name="Hips" say="My hips hurt" x="0.355" y="0.49" width="0.29" height="0.075" next="confirm"/>
    <item name="Right leg" say="My right leg hurts" x="0.36" y="0.57" width="0.135" height="0.355" next="confirm"/>
    <item name="Left leg" say="My left leg hurts" x="0.505" y="0.57" width="0.135" height="0.355" next="confirm"/>
    <item name="Right foot" say="My right foot hurts" x="0.3" y="0.93" width="0.19" height="0.06" next="confirm"/>
    <item name="Left foot" say="My left foot hurts" x="0.51" y="0.93" width="0.19" height="0.06" next="confirm"/>
</list>
