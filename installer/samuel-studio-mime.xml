<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="text/x-samuel-rules">
    <comment>SAMUEL rule set</comment>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.rules"/>
    <magic priority="60">
      <match type="string" value="ruleset " offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-samuel-experiment+json">
    <comment>Samuel Studio experiment</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.experiment.json" weight="60"/>
  </mime-type>
</mime-info>
