<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T07:50:12.560332+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="road.nod.xml"/>
        <edge-files value="road.edg.xml"/>
        <connection-files value="road.con.xml"/>
    </input>

    <output>
        <output-file value="road.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,250.00,0.00" origBoundary="0.00,0.00,250.00,0.00" projParameter="!"/>

    <edge id=":n000_w0" function="walkingarea">
        <lane id=":n000_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="2.00" shape="0.00,-1.60 0.00,-3.60 0.00,3.60 0.00,1.60"/>
    </edge>
    <edge id=":n030_0" function="internal">
        <lane id=":n030_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="29.00,0.00 31.00,0.00"/>
    </edge>
    <edge id=":n030_c0" function="crossing" crossingEdges="r000">
        <lane id=":n030_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="30.00,1.60 30.00,-1.60" outlineShape="29.00,1.60 29.00,-1.70 31.00,-2.10 31.00,-3.60 29.00,-3.60 29.00,-1.60 31.00,-1.60 31.00,1.60"/>
    </edge>
    <edge id=":n030_w0" function="walkingarea">
        <lane id=":n030_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="31.00,1.60 29.00,1.60 29.00,3.60 31.00,3.60 31.00,1.60"/>
    </edge>
    <edge id=":n030_w1" function="walkingarea">
        <lane id=":n030_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="31.00,-1.60 31.00,-3.60 29.00,-3.60 29.00,-1.60 31.00,-1.60"/>
    </edge>
    <edge id=":n050_0" function="internal">
        <lane id=":n050_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="49.00,0.00 51.00,0.00"/>
    </edge>
    <edge id=":n050_c0" function="crossing" crossingEdges="r030">
        <lane id=":n050_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="50.00,1.60 50.00,-1.60" outlineShape="49.00,1.60 49.00,-1.70 51.00,-2.10 51.00,-3.60 49.00,-3.60 49.00,-1.60 51.00,-1.60 51.00,1.60"/>
    </edge>
    <edge id=":n050_w0" function="walkingarea">
        <lane id=":n050_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="51.00,1.60 49.00,1.60 49.00,3.60 51.00,3.60 51.00,1.60"/>
    </edge>
    <edge id=":n050_w1" function="walkingarea">
        <lane id=":n050_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="51.00,-1.60 51.00,-3.60 49.00,-3.60 49.00,-1.60 51.00,-1.60"/>
    </edge>
    <edge id=":n070_0" function="internal">
        <lane id=":n070_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="69.00,0.00 71.00,0.00"/>
    </edge>
    <edge id=":n070_c0" function="crossing" crossingEdges="r050">
        <lane id=":n070_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="70.00,1.60 70.00,-1.60" outlineShape="69.00,1.60 69.00,-1.70 71.00,-2.10 71.00,-3.60 69.00,-3.60 69.00,-1.60 71.00,-1.60 71.00,1.60"/>
    </edge>
    <edge id=":n070_w0" function="walkingarea">
        <lane id=":n070_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="71.00,1.60 69.00,1.60 69.00,3.60 71.00,3.60 71.00,1.60"/>
    </edge>
    <edge id=":n070_w1" function="walkingarea">
        <lane id=":n070_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="71.00,-1.60 71.00,-3.60 69.00,-3.60 69.00,-1.60 71.00,-1.60"/>
    </edge>
    <edge id=":n090_0" function="internal">
        <lane id=":n090_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="88.00,0.00 92.00,0.00"/>
    </edge>
    <edge id=":n090_c0" function="crossing" crossingEdges="r070">
        <lane id=":n090_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="90.00,1.60 90.00,-1.60" outlineShape="88.00,1.60 88.00,-1.70 92.00,-1.60 92.00,-3.60 88.00,-3.60 88.00,-1.60 92.00,-1.60 92.00,1.60"/>
    </edge>
    <edge id=":n090_w0" function="walkingarea">
        <lane id=":n090_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="92.00,1.60 88.00,1.60 88.00,3.60 92.00,3.60 92.00,1.60"/>
    </edge>
    <edge id=":n090_w1" function="walkingarea">
        <lane id=":n090_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="92.00,-1.60 92.00,-3.60 88.00,-3.60 88.00,-1.60 92.00,-1.60"/>
    </edge>
    <edge id=":n110_0" function="internal">
        <lane id=":n110_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="109.00,0.00 111.00,0.00"/>
    </edge>
    <edge id=":n110_c0" function="crossing" crossingEdges="r090">
        <lane id=":n110_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="110.00,1.60 110.00,-1.60" outlineShape="109.00,1.60 109.00,-1.70 111.00,-2.10 111.00,-3.60 109.00,-3.60 109.00,-1.60 111.00,-1.60 111.00,1.60"/>
    </edge>
    <edge id=":n110_w0" function="walkingarea">
        <lane id=":n110_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="111.00,1.60 109.00,1.60 109.00,3.60 111.00,3.60 111.00,1.60"/>
    </edge>
    <edge id=":n110_w1" function="walkingarea">
        <lane id=":n110_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="111.00,-1.60 111.00,-3.60 109.00,-3.60 109.00,-1.60 111.00,-1.60"/>
    </edge>
    <edge id=":n130_0" function="internal">
        <lane id=":n130_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="129.00,0.00 131.00,0.00"/>
    </edge>
    <edge id=":n130_c0" function="crossing" crossingEdges="r110">
        <lane id=":n130_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="130.00,1.60 130.00,-1.60" outlineShape="129.00,1.60 129.00,-1.70 131.00,-2.10 131.00,-3.60 129.00,-3.60 129.00,-1.60 131.00,-1.60 131.00,1.60"/>
    </edge>
    <edge id=":n130_w0" function="walkingarea">
        <lane id=":n130_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="131.00,1.60 129.00,1.60 129.00,3.60 131.00,3.60 131.00,1.60"/>
    </edge>
    <edge id=":n130_w1" function="walkingarea">
        <lane id=":n130_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="131.00,-1.60 131.00,-3.60 129.00,-3.60 129.00,-1.60 131.00,-1.60"/>
    </edge>
    <edge id=":n150_0" function="internal">
        <lane id=":n150_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="148.00,0.00 152.00,0.00"/>
    </edge>
    <edge id=":n150_c0" function="crossing" crossingEdges="r130">
        <lane id=":n150_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="150.00,1.60 150.00,-1.60" outlineShape="148.00,1.60 148.00,-1.70 152.00,-1.60 152.00,-3.60 148.00,-3.60 148.00,-1.60 152.00,-1.60 152.00,1.60"/>
    </edge>
    <edge id=":n150_w0" function="walkingarea">
        <lane id=":n150_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="152.00,1.60 148.00,1.60 148.00,3.60 152.00,3.60 152.00,1.60"/>
    </edge>
    <edge id=":n150_w1" function="walkingarea">
        <lane id=":n150_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="152.00,-1.60 152.00,-3.60 148.00,-3.60 148.00,-1.60 152.00,-1.60"/>
    </edge>
    <edge id=":n170_0" function="internal">
        <lane id=":n170_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="169.00,0.00 171.00,0.00"/>
    </edge>
    <edge id=":n170_c0" function="crossing" crossingEdges="r150">
        <lane id=":n170_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="170.00,1.60 170.00,-1.60" outlineShape="169.00,1.60 169.00,-1.70 171.00,-2.10 171.00,-3.60 169.00,-3.60 169.00,-1.60 171.00,-1.60 171.00,1.60"/>
    </edge>
    <edge id=":n170_w0" function="walkingarea">
        <lane id=":n170_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="171.00,1.60 169.00,1.60 169.00,3.60 171.00,3.60 171.00,1.60"/>
    </edge>
    <edge id=":n170_w1" function="walkingarea">
        <lane id=":n170_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="171.00,-1.60 171.00,-3.60 169.00,-3.60 169.00,-1.60 171.00,-1.60"/>
    </edge>
    <edge id=":n190_0" function="internal">
        <lane id=":n190_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="189.00,0.00 191.00,0.00"/>
    </edge>
    <edge id=":n190_c0" function="crossing" crossingEdges="r170">
        <lane id=":n190_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="190.00,1.60 190.00,-1.60" outlineShape="189.00,1.60 189.00,-1.70 191.00,-2.10 191.00,-3.60 189.00,-3.60 189.00,-1.60 191.00,-1.60 191.00,1.60"/>
    </edge>
    <edge id=":n190_w0" function="walkingarea">
        <lane id=":n190_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="191.00,1.60 189.00,1.60 189.00,3.60 191.00,3.60 191.00,1.60"/>
    </edge>
    <edge id=":n190_w1" function="walkingarea">
        <lane id=":n190_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="191.00,-1.60 191.00,-3.60 189.00,-3.60 189.00,-1.60 191.00,-1.60"/>
    </edge>
    <edge id=":n210_0" function="internal">
        <lane id=":n210_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="209.00,0.00 211.00,0.00"/>
    </edge>
    <edge id=":n210_c0" function="crossing" crossingEdges="r190">
        <lane id=":n210_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="210.00,1.60 210.00,-1.60" outlineShape="209.00,1.60 209.00,-1.70 211.00,-2.10 211.00,-3.60 209.00,-3.60 209.00,-1.60 211.00,-1.60 211.00,1.60"/>
    </edge>
    <edge id=":n210_w0" function="walkingarea">
        <lane id=":n210_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="211.00,1.60 209.00,1.60 209.00,3.60 211.00,3.60 211.00,1.60"/>
    </edge>
    <edge id=":n210_w1" function="walkingarea">
        <lane id=":n210_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="211.00,-1.60 211.00,-3.60 209.00,-3.60 209.00,-1.60 211.00,-1.60"/>
    </edge>
    <edge id=":n230_0" function="internal">
        <lane id=":n230_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.00" width="3.20" shape="229.00,0.00 231.00,0.00"/>
    </edge>
    <edge id=":n230_c0" function="crossing" crossingEdges="r210">
        <lane id=":n230_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="2.00" shape="230.00,1.60 230.00,-1.60" outlineShape="229.00,1.60 229.00,-1.70 231.00,-2.10 231.00,-3.60 229.00,-3.60 229.00,-1.60 231.00,-1.60 231.00,1.60"/>
    </edge>
    <edge id=":n230_w0" function="walkingarea">
        <lane id=":n230_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="231.00,1.60 229.00,1.60 229.00,3.60 231.00,3.60 231.00,1.60"/>
    </edge>
    <edge id=":n230_w1" function="walkingarea">
        <lane id=":n230_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="2.00" shape="231.00,-1.60 231.00,-3.60 229.00,-3.60 229.00,-1.60 231.00,-1.60"/>
    </edge>
    <edge id=":n250_w0" function="walkingarea">
        <lane id=":n250_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="2.00" shape="250.00,1.60 250.00,3.60 250.00,-3.60 250.00,-1.60"/>
    </edge>

    <edge id="f000" from="n030" to="n000" priority="1" spreadType="roadCenter">
        <lane id="f000_0" index="0" allow="pedestrian" speed="2.78" length="29.00" width="2.00" shape="29.00,2.60 0.00,2.60"/>
    </edge>
    <edge id="f030" from="n050" to="n030" priority="1" spreadType="roadCenter">
        <lane id="f030_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="49.00,2.60 31.00,2.60"/>
    </edge>
    <edge id="f050" from="n070" to="n050" priority="1" spreadType="roadCenter">
        <lane id="f050_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="69.00,2.60 51.00,2.60"/>
    </edge>
    <edge id="f070" from="n090" to="n070" priority="1" spreadType="roadCenter">
        <lane id="f070_0" index="0" allow="pedestrian" speed="2.78" length="17.00" width="2.00" shape="88.00,2.60 71.00,2.60"/>
    </edge>
    <edge id="f090" from="n110" to="n090" priority="1" spreadType="roadCenter">
        <lane id="f090_0" index="0" allow="pedestrian" speed="2.78" length="17.00" width="2.00" shape="109.00,2.60 92.00,2.60"/>
    </edge>
    <edge id="f110" from="n130" to="n110" priority="1" spreadType="roadCenter">
        <lane id="f110_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="129.00,2.60 111.00,2.60"/>
    </edge>
    <edge id="f130" from="n150" to="n130" priority="1" spreadType="roadCenter">
        <lane id="f130_0" index="0" allow="pedestrian" speed="2.78" length="17.00" width="2.00" shape="148.00,2.60 131.00,2.60"/>
    </edge>
    <edge id="f150" from="n170" to="n150" priority="1" spreadType="roadCenter">
        <lane id="f150_0" index="0" allow="pedestrian" speed="2.78" length="17.00" width="2.00" shape="169.00,2.60 152.00,2.60"/>
    </edge>
    <edge id="f170" from="n190" to="n170" priority="1" spreadType="roadCenter">
        <lane id="f170_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="189.00,2.60 171.00,2.60"/>
    </edge>
    <edge id="f190" from="n210" to="n190" priority="1" spreadType="roadCenter">
        <lane id="f190_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="209.00,2.60 191.00,2.60"/>
    </edge>
    <edge id="f210" from="n230" to="n210" priority="1" spreadType="roadCenter">
        <lane id="f210_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="229.00,2.60 211.00,2.60"/>
    </edge>
    <edge id="f230" from="n250" to="n230" priority="1" spreadType="roadCenter">
        <lane id="f230_0" index="0" allow="pedestrian" speed="2.78" length="19.00" width="2.00" shape="250.00,2.60 231.00,2.60"/>
    </edge>
    <edge id="r000" from="n000" to="n030" priority="2" spreadType="roadCenter">
        <lane id="r000_0" index="0" allow="pedestrian" speed="13.89" length="29.00" width="2.00" shape="0.00,-2.60 29.00,-2.60"/>
        <lane id="r000_1" index="1" disallow="pedestrian" speed="13.89" length="29.00" width="3.20" shape="0.00,0.00 29.00,0.00"/>
    </edge>
    <edge id="r030" from="n030" to="n050" priority="2" spreadType="roadCenter">
        <lane id="r030_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="31.00,-2.60 49.00,-2.60"/>
        <lane id="r030_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="31.00,0.00 49.00,0.00"/>
    </edge>
    <edge id="r050" from="n050" to="n070" priority="2" spreadType="roadCenter">
        <lane id="r050_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="51.00,-2.60 69.00,-2.60"/>
        <lane id="r050_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="51.00,0.00 69.00,0.00"/>
    </edge>
    <edge id="r070" from="n070" to="n090" priority="2" spreadType="roadCenter">
        <lane id="r070_0" index="0" allow="pedestrian" speed="13.89" length="17.00" width="2.00" shape="71.00,-2.60 88.00,-2.60"/>
        <lane id="r070_1" index="1" disallow="pedestrian" speed="13.89" length="17.00" width="3.20" shape="71.00,0.00 88.00,0.00"/>
    </edge>
    <edge id="r090" from="n090" to="n110" priority="2" spreadType="roadCenter">
        <lane id="r090_0" index="0" allow="pedestrian" speed="13.89" length="17.00" width="2.00" shape="92.00,-2.60 109.00,-2.60"/>
        <lane id="r090_1" index="1" disallow="pedestrian" speed="13.89" length="17.00" width="3.20" shape="92.00,0.00 109.00,0.00"/>
    </edge>
    <edge id="r110" from="n110" to="n130" priority="2" spreadType="roadCenter">
        <lane id="r110_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="111.00,-2.60 129.00,-2.60"/>
        <lane id="r110_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="111.00,0.00 129.00,0.00"/>
    </edge>
    <edge id="r130" from="n130" to="n150" priority="2" spreadType="roadCenter">
        <lane id="r130_0" index="0" allow="pedestrian" speed="13.89" length="17.00" width="2.00" shape="131.00,-2.60 148.00,-2.60"/>
        <lane id="r130_1" index="1" disallow="pedestrian" speed="13.89" length="17.00" width="3.20" shape="131.00,0.00 148.00,0.00"/>
    </edge>
    <edge id="r150" from="n150" to="n170" priority="2" spreadType="roadCenter">
        <lane id="r150_0" index="0" allow="pedestrian" speed="13.89" length="17.00" width="2.00" shape="152.00,-2.60 169.00,-2.60"/>
        <lane id="r150_1" index="1" disallow="pedestrian" speed="13.89" length="17.00" width="3.20" shape="152.00,0.00 169.00,0.00"/>
    </edge>
    <edge id="r170" from="n170" to="n190" priority="2" spreadType="roadCenter">
        <lane id="r170_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="171.00,-2.60 189.00,-2.60"/>
        <lane id="r170_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="171.00,0.00 189.00,0.00"/>
    </edge>
    <edge id="r190" from="n190" to="n210" priority="2" spreadType="roadCenter">
        <lane id="r190_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="191.00,-2.60 209.00,-2.60"/>
        <lane id="r190_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="191.00,0.00 209.00,0.00"/>
    </edge>
    <edge id="r210" from="n210" to="n230" priority="2" spreadType="roadCenter">
        <lane id="r210_0" index="0" allow="pedestrian" speed="13.89" length="18.00" width="2.00" shape="211.00,-2.60 229.00,-2.60"/>
        <lane id="r210_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.20" shape="211.00,0.00 229.00,0.00"/>
    </edge>
    <edge id="r230" from="n230" to="n250" priority="2" spreadType="roadCenter">
        <lane id="r230_0" index="0" allow="pedestrian" speed="13.89" length="19.00" width="2.00" shape="231.00,-2.60 250.00,-2.60"/>
        <lane id="r230_1" index="1" disallow="pedestrian" speed="13.89" length="19.00" width="3.20" shape="231.00,0.00 250.00,0.00"/>
    </edge>

    <junction id="n000" type="dead_end" x="0.00" y="0.00" incLanes="f000_0" intLanes="" shape="0.00,1.60 0.00,3.60 0.00,1.60"/>
    <junction id="n030" type="priority" x="30.00" y="0.00" incLanes="f030_0 r000_0 r000_1 :n030_w0_0" intLanes=":n030_0_0 :n030_c0_0" shape="31.00,3.60 31.00,-3.60 29.00,-3.60 29.00,3.60">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n050" type="priority" x="50.00" y="0.00" incLanes="f050_0 r030_0 r030_1 :n050_w0_0" intLanes=":n050_0_0 :n050_c0_0" shape="51.00,3.60 51.00,-3.60 49.00,-3.60 49.00,3.60">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n070" type="priority" x="70.00" y="0.00" incLanes="f070_0 r050_0 r050_1 :n070_w0_0" intLanes=":n070_0_0 :n070_c0_0" shape="71.00,3.60 71.00,-3.60 69.00,-3.60 69.00,3.60">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n090" type="priority" x="90.00" y="0.00" incLanes="f090_0 r070_0 r070_1 :n090_w0_0" intLanes=":n090_0_0 :n090_c0_0" shape="92.00,3.60 92.00,-3.60 88.00,-3.60 88.00,3.60">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n110" type="priority" x="110.00" y="0.00" incLanes="f110_0 r090_0 r090_1 :n110_w0_0" intLanes=":n110_0_0 :n110_c0_0" shape="111.00,3.60 111.00,-3.60 109.00,-3.60 109.00,3.60">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n130" type="priority" x="130.00" y="0.00" incLanes="f130_0 r110_0 r110_1 :n130_w0_0" intLanes=":n130_0_0 :n130_c0_0" shape="131.00,3.60 131.00,-3.60 129.00,-3.60 129.00,3.60">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n150" type="priority" x="150.00" y="0.00" incLanes="f150_0 r130_0 r130_1 :n150_w0_0" intLanes=":n150_0_0 :n150_c0_0" shape="152.00,3.60 152.00,-3.60 148.00,-3.60 148.00,3.60">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="n170" type="priority" x="170.00" y="0.00" incLanes="f170_0 r150_0 r150_1 :n170_w0_0" intLanes=":n170_0_0 :n170_c0_0" shape="171.00,3.60 171.00,-3.60 169.00,-3.60 169.00,3.60">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n190" type="priority" x="190.00" y="0.00" incLanes="f190_0 r170_0 r170_1 :n190_w0_0" intLanes=":n190_0_0 :n190_c0_0" shape="191.00,3.60 191.00,-3.60 189.00,-3.60 189.00,3.60">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n210" type="priority" x="210.00" y="0.00" incLanes="f210_0 r190_0 r190_1 :n210_w0_0" intLanes=":n210_0_0 :n210_c0_0" shape="211.00,3.60 211.00,-3.60 209.00,-3.60 209.00,3.60">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n230" type="priority" x="230.00" y="0.00" incLanes="f230_0 r210_0 r210_1 :n230_w0_0" intLanes=":n230_0_0 :n230_c0_0" shape="231.00,3.60 231.00,-3.60 229.00,-3.60 229.00,3.60">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="n250" type="dead_end" x="250.00" y="0.00" incLanes="r230_0 r230_1" intLanes="" shape="250.00,1.60 250.00,-3.60 250.00,1.60"/>

    <connection from="r000" to="r030" fromLane="1" toLane="1" via=":n030_0_0" dir="s" state="M"/>
    <connection from="r030" to="r050" fromLane="1" toLane="1" via=":n050_0_0" dir="s" state="M"/>
    <connection from="r050" to="r070" fromLane="1" toLane="1" via=":n070_0_0" dir="s" state="M"/>
    <connection from="r070" to="r090" fromLane="1" toLane="1" via=":n090_0_0" dir="s" state="m"/>
    <connection from="r090" to="r110" fromLane="1" toLane="1" via=":n110_0_0" dir="s" state="M"/>
    <connection from="r110" to="r130" fromLane="1" toLane="1" via=":n130_0_0" dir="s" state="M"/>
    <connection from="r130" to="r150" fromLane="1" toLane="1" via=":n150_0_0" dir="s" state="m"/>
    <connection from="r150" to="r170" fromLane="1" toLane="1" via=":n170_0_0" dir="s" state="M"/>
    <connection from="r170" to="r190" fromLane="1" toLane="1" via=":n190_0_0" dir="s" state="M"/>
    <connection from="r190" to="r210" fromLane="1" toLane="1" via=":n210_0_0" dir="s" state="M"/>
    <connection from="r210" to="r230" fromLane="1" toLane="1" via=":n230_0_0" dir="s" state="M"/>

    <connection from=":n030_0" to="r030" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n050_0" to="r050" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n070_0" to="r070" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n090_0" to="r090" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n110_0" to="r110" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n130_0" to="r130" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n150_0" to="r150" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n170_0" to="r170" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n190_0" to="r190" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n210_0" to="r210" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n230_0" to="r230" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":n000_w0" to="r000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f000" to=":n000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n030_c0" to=":n030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n030_w0" to=":n030_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n030_w0" to="f000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f030" to=":n030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n030_w1" to="r030" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r000" to=":n030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n050_c0" to=":n050_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n050_w0" to=":n050_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n050_w0" to="f030" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f050" to=":n050_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n050_w1" to="r050" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r030" to=":n050_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n070_c0" to=":n070_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n070_w0" to=":n070_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n070_w0" to="f050" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f070" to=":n070_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n070_w1" to="r070" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r050" to=":n070_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n090_c0" to=":n090_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n090_w0" to=":n090_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n090_w0" to="f070" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f090" to=":n090_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n090_w1" to="r090" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r070" to=":n090_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n110_c0" to=":n110_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n110_w0" to=":n110_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n110_w0" to="f090" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f110" to=":n110_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n110_w1" to="r110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r090" to=":n110_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n130_c0" to=":n130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n130_w0" to=":n130_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n130_w0" to="f110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f130" to=":n130_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n130_w1" to="r130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r110" to=":n130_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n150_c0" to=":n150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n150_w0" to=":n150_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n150_w0" to="f130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f150" to=":n150_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n150_w1" to="r150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r130" to=":n150_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n170_c0" to=":n170_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n170_w0" to=":n170_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n170_w0" to="f150" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f170" to=":n170_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n170_w1" to="r170" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r150" to=":n170_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n190_c0" to=":n190_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n190_w0" to=":n190_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n190_w0" to="f170" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f190" to=":n190_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n190_w1" to="r190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r170" to=":n190_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n210_c0" to=":n210_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n210_w0" to=":n210_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n210_w0" to="f190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f210" to=":n210_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n210_w1" to="r210" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r190" to=":n210_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n230_c0" to=":n230_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n230_w0" to=":n230_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n230_w0" to="f210" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="f230" to=":n230_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n230_w1" to="r230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r210" to=":n230_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n250_w0" to="f230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r230" to=":n250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
