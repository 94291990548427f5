<quadrobot version="1">
    <handlers>
        <handler plugin="KeySwitch" id="sw"/>
        <handler plugin="AutoScroll" id="sw"/>
    </handlers>
    <screens><screen id="yes" type="YesNoSelector"/></screens>
</quadrobot>
