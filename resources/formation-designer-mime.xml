<?xml version="1.0" encoding="UTF-8"?>
<!-- Formation Designer scenario files (docs/scenario-format.md): JSON whose
     "format" is "formation-designer-scenario". Installed to
     share/mime/packages; run update-mime-database after installing. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-formation-scenario">
    <comment>Formation Designer scenario</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="formation-designer"/>
    <magic priority="80">
      <match type="string" value="&quot;formation-designer-scenario&quot;" offset="0:1024"/>
    </magic>
  </mime-type>
</mime-info>
