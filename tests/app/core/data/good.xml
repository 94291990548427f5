<?xml version="1.0" encoding="UTF-8"?>
<!-- a comment the therapist wrote -->
<quadrobot version="1">
    <logging level="debug" viewer="error" viewerVisible="false" dir="logs"/>
    <style theme="high-contrast" fontSize="60" highlightColor="#ff0000" highlightWidth="20"/>
    <handlers>
        <handler plugin="AutoScroll" id="scan1"><param name="interval" value="800"/></handler>
        <handler plugin="AutoScroll" id="scan2" enabled="false"><param name="interval">900</param></handler>
        <handler plugin="KeySwitch" id="keys"/>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <futureFeature answer="42"><child/></futureFeature>
    <screens start="main">
        <screen id="main" type="ItemSelector" list="list.xml" columns="4"/>
        <screen id="yesno" type="YesNoSelector" questions="A?|B?"/>
    </screens>
</quadrobot>
