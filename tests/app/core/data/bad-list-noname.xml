<list>
    <item name="A"/>
    <item next="x"/>
</list>
