<Parameters SimTime="12.5"/>
