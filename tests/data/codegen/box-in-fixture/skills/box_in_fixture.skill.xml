<?xml version="1.0"?>
<SkillSpecification>
    <Frame id="f1">
        <origin>[420, 10, 38]</origin>
        <quaternion>[1, 0, 0, 0]</quaternion>
    </Frame>
    <ToolTransform id="tool1">
        <trans>[0, 0, 113.2]</trans>
        <quaternion>[1, 0, 0, 0]</quaternion>
    </ToolTransform>
    <ImpedanceControlParams id="z-controller">
        <M>0.01</M>
        <D>0.2</D>
    </ImpedanceControlParams>
    <ImpedanceControlParams id="y-controller">
        <M>0.02</M>
        <D>0.6</D>
    </ImpedanceControlParams>
    <Action id="z-search" tool="tool1">
        <Direction>
            <searchVelocity unit="mm/s">-30</searchVelocity>
            <motionframe>f1</motionframe>
            <motiondir>z</motiondir>
            <threshold unit="N">3</threshold>
        </Direction>
    </Action>
    <Action id="y-search" tool="tool1">
        <Direction>
            <searchVelocity unit="mm/s">-40</searchVelocity>
            <motionframe>f1</motionframe>
            <motiondir>y</motiondir>
            <threshold unit="N">3</threshold>
        </Direction>
        <Constraint>
            <type>forcecontrolled</type>
            <controllerId>z-controller</controllerId>
            <motionframe>f1</motionframe>
            <motiondir>z</motiondir>
            <value unit="N">3</value>
        </Constraint>
    </Action>
    <Action id="x-search" tool="tool1">
        <Direction>
            <searchVelocity unit="mm/s">40</searchVelocity>
            <motionframe>f1</motionframe>
            <motiondir>x</motiondir>
            <threshold unit="N">-6</threshold>
        </Direction>
        <Constraint>
            <type>forcecontrolled</type>
            <controllerId>y-controller</controllerId>
            <motionframe>f1</motionframe>
            <motiondir>y</motiondir>
            <value unit="N">3</value>
        </Constraint>
        <Constraint>
            <type>forcecontrolled</type>
            <controllerId>z-controller</controllerId>
            <motionframe>f1</motionframe>
            <motiondir>z</motiondir>
            <value unit="N">2</value>
        </Constraint>
    </Action>
</SkillSpecification>
