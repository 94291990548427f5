<?xml version="1.0" encoding="UTF-8"?>
<!-- The main menu: a 4x4 grid. Each need leads to a confirmation (Yes/No) and back;
     "Pain" opens the body map, "Write" the keyboard, "Questions" the Yes/No screen for the
     caregiver's questions. Cell 12 is "Call nurse" (the thesis 5.2 task). -->
<list title="" rows="4" columns="4">
    <item name="Water" next="confirm"/>
    <item name="Food" next="confirm"/>
    <item name="Pain" next="body"/>
    <item name="Toilet" next="confirm"/>
    <item name="Too hot" next="confirm"/>
    <item name="Too cold" next="confirm"/>
    <item name="Turn me" next="confirm"/>
    <item name="Glasses" next="confirm"/>
    <item name="TV / Music">
        <item name="Television" next="confirm"/>
        <item name="Music" next="confirm"/>
    </item>
    <item name="Write" next="keyboard"/>
    <item name="Light" next="confirm"/>
    <item name="Call nurse" next="confirm"/>
    <item name="Bed up" next="confirm"/>
    <item name="Bed down" next="confirm"/>
    <item name="Tired" next="confirm"/>
    <item name="Questions" next="yesno"/>
</list>
