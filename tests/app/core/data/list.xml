<?xml version="1.0" encoding="UTF-8"?>
<list title="Main" rows="2" columns="3">
    <item name="Water" next="yesno"/>
    <item name="Food">
        <item name="Drinks">
            <item name="Juice" next="yesno"/>
            <item name="Cola" next="yesno"/>
        </item>
        <item name="Snacks" next="yesno"/>
    </item>
    <item name="Pain" say="I am in pain" next="yesno"/>
</list>
