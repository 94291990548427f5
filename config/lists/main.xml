<?xml version="1.0" encoding="UTF-8"?>
<!-- The main menu: a 4x4 grid. Each need leads to a confirmation (Yes/No) and back;
     "Pain" opens the body map, "Write" the keyboard, "Questions" the Yes/No screen for the
     caregiver's questions. Cell 12 is "Call nurse" (the thesis 5.2 task).
     Actions (docs/actions.md) reach the room through the MQTT broker of the main file's
     <actions><mqtt .../></actions>: the topics follow Home Assistant / Zigbee2MQTT naming. -->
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
    <item name="Light">
        <action type="mqtt" topic="home/bedroom/light/set" payload="TOGGLE" qos="1"/>
    </item>
    <item name="Call nurse" say="Please come, I need help" next="confirm">
        <!-- The caregiver alert: a chime in the room, a message on this screen, and the alert
             on the bus for the caregiver's phone or the nurse call system (waits up to 60 s
             for a broker that is restarting). It goes out at once, before the confirmation
             question: a patient who cannot answer any more is still heard. "No" (selected by
             mistake) sends a cancellation, "Yes" a confirmation (docs/actions.md). -->
        <action type="sound" file="../sounds/attention.wav"/>
        <action type="message" text="The patient asks for the nurse"/>
        <action type="mqtt" topic="quadrobot/alert" qos="1" timeout="60000"
                payload='{"alert":"attention","item":"{item}","screen":"{screen}","time":"{time}"}'/>
        <action type="mqtt" topic="quadrobot/alert" qos="1" timeout="60000" when="cancelled"
                payload='{"alert":"cancelled","item":"{item}","screen":"{screen}","time":"{time}"}'/>
        <action type="message" when="cancelled" text="Nurse call cancelled"/>
        <action type="mqtt" topic="quadrobot/alert" qos="1" timeout="60000" when="confirmed"
                payload='{"alert":"confirmed","item":"{item}","screen":"{screen}","time":"{time}"}'/>
    </item>
    <!-- The bed motor runs only while the patient keeps selecting (hold-to-run); 0.8 s without
         a select stops it (dead-man), and so does moving to another item. -->
    <item name="Bed up">
        <action type="mqtt" topic="home/bed/head/set" payload="UP" hold="true" repeat="250"
                deadman="800"/>
        <action type="mqtt" topic="home/bed/head/set" payload="STOP" when="stop"/>
    </item>
    <item name="Bed down">
        <action type="mqtt" topic="home/bed/head/set" payload="DOWN" hold="true" repeat="250"
                deadman="800"/>
        <action type="mqtt" topic="home/bed/head/set" payload="STOP" when="stop"/>
    </item>
    <item name="Tired" next="confirm"/>
    <item name="Questions" next="yesno"/>
</list>
