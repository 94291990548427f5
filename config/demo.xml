<?xml version="1.0" encoding="UTF-8"?>
<!-- The demo without hardware (scripts/run.sh on a machine with no devices): a scripted
     virtual device walks to cell 12 ("Call nurse"), selects it and answers Yes. Selecting it
     sends the caregiver alert (lists/main.xml) to the MQTT broker scripts/run.sh starts on
     127.0.0.1:18830 for the demo; the answer is spoken. -->
<quadrobot version="1">
    <logging level="info" viewer="info,warning,error,critical" viewerVisible="true"/>
    <style theme="default" fontSize="44" highlightColor="#ffd400" highlightWidth="14"
           fullScreen="true"/>
    <handlers>
        <handler plugin="KeySwitch" id="keyboard"/>
        <handler plugin="ScriptedInput" id="demo">
            <param name="script" value="scripts/demo.txt"/>
            <param name="startDelay" value="1000"/>
        </handler>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <actions feedback="3000">
        <mqtt host="127.0.0.1" port="18830" clientId="quadrobot-demo"
              objectTopic="quadrobot/object/selected"/>
        <speech language="en" rate="160" speakAnswers="true"/>
    </actions>
    <screens start="main">
        <screen id="main" type="ItemSelector" list="lists/main.xml"/>
        <screen id="confirm" type="YesNoSelector" questions="Is that what you want?" next="main"/>
        <screen id="body" type="CustomList" list="lists/bodymap.xml"/>
        <screen id="keyboard" type="TextInput" layout="layouts/t9.xml" exit="main"
                deleteAfterLastKey="false" undoCommand="moveBackward" undoWindow="3000"/>
        <screen id="yesno" type="YesNoSelector"
                questions="Are you in pain?|Are you thirsty?|Are you comfortable?"/>
    </screens>
</quadrobot>
