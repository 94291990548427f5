<quadrobot version="7">
    <handlers><handler plugin="KeySwitch"/></handlers>
    <screens><screen id="yes" type="YesNoSelector"/></screens>
</quadrobot>
