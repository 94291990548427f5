<?xml version="1.0" encoding="UTF-8"?>
<!-- T9 (text on 9 keys) multi-tap keyboard, used in the thesis 5.2 "chest" task. Selecting a
     key again within multitapTimeout ms replaces the letter by the key's next one
     (abc: a, b, c, a...); another key, or the timeout, makes the letter final. -->
<layout name="T9" multitap="true" multitapTimeout="1500">
    <row>
        <key label=".,?! 1" chars=".,?!1"/>
        <key label="abc 2" chars="abc2"/>
        <key label="def 3" chars="def3"/>
    </row>
    <row>
        <key label="ghi 4" chars="ghi4"/>
        <key label="jkl 5" chars="jkl5"/>
        <key label="mno 6" chars="mno6"/>
    </row>
    <row>
        <key label="pqrs 7" chars="pqrs7"/>
        <key label="tuv 8" chars="tuv8"/>
        <key label="wxyz 9" chars="wxyz9"/>
    </row>
    <row>
        <key action="space"/><key action="delete"/><key action="clear"/><key action="exit"/>
        <key action="speak"/>
    </row>
</layout>
