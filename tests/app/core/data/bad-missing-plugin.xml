<quadrobot version="1">
    <handlers>
        <handler id="sw"/>
    </handlers>
    <screens><screen id="yes" type="YesNoSelector"/></screens>
</quadrobot>
