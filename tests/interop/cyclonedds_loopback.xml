<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS configuration of an external tool talking to passid on this host (idl/README.md,
     "An external tool"): loopback only, no multicast, unicast discovery of the Fast DDS
     participants at the well-known ports of participant indices 0..31 on 127.0.0.1 (passid's
     profile pings the same 32 indices, maxInitialPeersRange 32). Use it with
     CYCLONEDDS_URI=file:///path/to/cyclonedds_loopback.xml -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <!-- Cyclone announces itself every 30 s by default; passid's participants learn of it
           from these announcements (they start after it), so announce every second -->
      <SPDPInterval>1s</SPDPInterval>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
