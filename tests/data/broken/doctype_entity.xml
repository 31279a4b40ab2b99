<?xml version="1.0"?>
<!DOCTYPE Lab [
  <!ENTITY big "xxxxxxxxxxxxxxxx">
]>
<Lab Name="&big;" Width="28" Height="14"/>
