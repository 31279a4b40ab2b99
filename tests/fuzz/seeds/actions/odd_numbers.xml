<Actions LeftMotor=" 0.1" RightMotor="0x10"/>
