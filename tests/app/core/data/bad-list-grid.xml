<list rows="1" columns="2">
    <item name="A"/><item name="B"/><item name="C"/>
</list>
