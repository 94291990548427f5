<?xml version="1.0"?>
<quadrobot version="1">
    <handlers>
        <handler plugin="KeySwitch" id="keys">
    </handlers>
</quadrobot>
