<?xml version="1.0" encoding="UTF-8"?>
<!-- The file types quatview opens that shared-mime-info 2.2 does not define
     (it has model/obj and model/stl), and quatview's camera sessions. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-quatview-session">
    <comment>quatview camera session</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.qvsession" weight="60"/>
    <glob pattern="*.qvsession.json" weight="60"/>
    <!-- Sessions saved as plain .json: the writer puts "format" first. -->
    <magic priority="80">
      <match type="string" value="&quot;format&quot;: &quot;quatview-session&quot;" offset="0:64"/>
    </magic>
  </mime-type>
  <mime-type type="model/x-ply">
    <comment>PLY polygon mesh</comment>
    <acronym>PLY</acronym>
    <expanded-acronym>Polygon File Format</expanded-acronym>
    <generic-icon name="image-x-generic"/>
    <glob pattern="*.ply"/>
    <magic priority="50">
      <match type="string" value="ply\n" offset="0"/>
      <match type="string" value="ply\r\n" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="model/x-off">
    <comment>OFF polygon mesh (Geomview Object File Format)</comment>
    <acronym>OFF</acronym>
    <expanded-acronym>Object File Format</expanded-acronym>
    <generic-icon name="image-x-generic"/>
    <glob pattern="*.off"/>
  </mime-type>
  <mime-type type="model/x-openmesh">
    <comment>OpenMesh binary mesh</comment>
    <generic-icon name="image-x-generic"/>
    <glob pattern="*.om"/>
  </mime-type>
</mime-info>
