<?xml version="1.0" encoding="UTF-8"?>
<!-- Lithuanian QWERTY (thesis 3.5.16): the Lithuanian letters ą č ę ė į š ų ū ž take the
     number row, as on the standard Lithuanian keyboard; the rest is QWERTY. -->
<layout name="QWERTY (LT)" multitap="false">
    <row>
        <key chars="ą"/><key chars="č"/><key chars="ę"/><key chars="ė"/><key chars="į"/>
        <key chars="š"/><key chars="ų"/><key chars="ū"/><key chars="ž"/><key chars="?"/>
    </row>
    <row>
        <key chars="q"/><key chars="w"/><key chars="e"/><key chars="r"/><key chars="t"/>
        <key chars="y"/><key chars="u"/><key chars="i"/><key chars="o"/><key chars="p"/>
    </row>
    <row>
        <key chars="a"/><key chars="s"/><key chars="d"/><key chars="f"/><key chars="g"/>
        <key chars="h"/><key chars="j"/><key chars="k"/><key chars="l"/><key chars="."/>
    </row>
    <row>
        <key chars="z"/><key chars="x"/><key chars="c"/><key chars="v"/><key chars="b"/>
        <key chars="n"/><key chars="m"/><key chars=","/>
    </row>
    <row>
        <key action="space"/><key action="delete"/><key action="clear"/><key action="exit"/>
        <key action="speak"/>
    </row>
</layout>
