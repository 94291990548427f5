<quadrobot version="1">
    <screens><screen id="yes" type="YesNoSelector"/></screens>
</quadrobot>
