<?xml version="1.0" encoding="UTF-8"?>
<!-- File types the desktop program opens (shared-mime-info). The design
     file is the program's own; .ork, .rkt and .CDX1 are the designs of
     OpenRocket, RockSim and RASAero II, which it imports. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-rocketsim-design">
    <comment>Rocketry Simulator design</comment>
    <comment xml:lang="de">Rocketry-Simulator-Entwurf</comment>
    <comment xml:lang="fr">Conception Rocketry Simulator</comment>
    <sub-class-of type="application/xml"/>
    <generic-icon name="application-x-generic"/>
    <glob pattern="*.rsim"/>
    <root-XML namespaceURI="" localName="RocketSimDesign"/>
  </mime-type>
  <mime-type type="application/x-openrocket">
    <comment>OpenRocket design</comment>
    <comment xml:lang="de">OpenRocket-Entwurf</comment>
    <comment xml:lang="fr">Conception OpenRocket</comment>
    <generic-icon name="application-x-generic"/>
    <glob pattern="*.ork"/>
  </mime-type>
  <mime-type type="application/x-rocksim">
    <comment>RockSim design</comment>
    <comment xml:lang="de">RockSim-Entwurf</comment>
    <comment xml:lang="fr">Conception RockSim</comment>
    <sub-class-of type="application/xml"/>
    <generic-icon name="application-x-generic"/>
    <glob pattern="*.rkt"/>
    <root-XML namespaceURI="" localName="RockSimDocument"/>
  </mime-type>
  <mime-type type="application/x-rasaero">
    <comment>RASAero II design</comment>
    <comment xml:lang="de">RASAero-II-Entwurf</comment>
    <comment xml:lang="fr">Conception RASAero II</comment>
    <sub-class-of type="application/xml"/>
    <generic-icon name="application-x-generic"/>
    <glob pattern="*.cdx1"/>
    <root-XML namespaceURI="" localName="RASAeroDocument"/>
  </mime-type>
</mime-info>
