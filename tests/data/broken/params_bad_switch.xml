<Parameters SimTime="100" GPS="Maybe"/>
