<quadrobot version="1">
    <style fontSize="huge"/>
    <handlers><handler plugin="KeySwitch"/></handlers>
    <screens><screen id="yes" type="YesNoSelector"/></screens>
</quadrobot>
