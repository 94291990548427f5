<quadrobot version="1">
    <handlers><handler plugin="KeySwitch"/></handlers>
    <screens start="nowhere"><screen id="yes" type="YesNoSelector"/></screens>
</quadrobot>
