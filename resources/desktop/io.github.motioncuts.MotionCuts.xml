<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- MIME types for MotionCuts projects and the motion-capture clips it opens. shared-mime-info
     has none for Acclaim AMC or BVH (*.asf there is the unrelated Windows Media container). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-motioncuts-project">
    <comment>MotionCuts project</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.mcproj"/>
    <magic priority="60">
      <match type="string" value="&quot;motioncuts-project&quot;" offset="0:256"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-acclaim-amc">
    <comment>Acclaim motion capture clip</comment>
    <acronym>AMC</acronym>
    <expanded-acronym>Acclaim Motion Capture</expanded-acronym>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.amc"/>
  </mime-type>
  <mime-type type="application/x-bvh">
    <comment>BioVision Hierarchy motion capture clip</comment>
    <acronym>BVH</acronym>
    <expanded-acronym>BioVision Hierarchy</expanded-acronym>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.bvh"/>
    <magic priority="50">
      <match type="string" value="HIERARCHY" offset="0"/>
    </magic>
  </mime-type>
</mime-info>
