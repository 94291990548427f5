<config><handlers/></config>
