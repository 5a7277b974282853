<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-curve-designer">
    <comment>Curve Designer project</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="application-x-generic"/>
    <icon name="application-x-curve-designer"/>
    <glob pattern="*.curves"/>
    <magic priority="60">
      <match type="string" value="&quot;format&quot;: &quot;curve-designer&quot;" offset="0:64"/>
    </magic>
  </mime-type>
</mime-info>
