<?xml version="1.0" encoding="UTF-8"?>
<!-- QWERTY keyboard for the TextInput screen (thesis 3.5.16). One key per letter; keys are
     walked row by row, left to right. Edit freely: docs/configuration.md, "Screens". -->
<layout name="QWERTY" multitap="false">
    <row>
        <key chars="q"/><key chars="w"/><key chars="e"/><key chars="r"/><key chars="t"/>
        <key chars="y"/><key chars="u"/><key chars="i"/><key chars="o"/><key chars="p"/>
    </row>
    <row>
        <key chars="a"/><key chars="s"/><key chars="d"/><key chars="f"/><key chars="g"/>
        <key chars="h"/><key chars="j"/><key chars="k"/><key chars="l"/><key chars="?"/>
    </row>
    <row>
        <key chars="z"/><key chars="x"/><key chars="c"/><key chars="v"/><key chars="b"/>
        <key chars="n"/><key chars="m"/><key chars=","/><key chars="."/><key chars="!"/>
    </row>
    <row>
        <key action="space"/><key action="delete"/><key action="clear"/><key action="exit"/>
        <key action="speak"/>
    </row>
</layout>
