<?xml version="1.0" encoding="UTF-8" ?>
<!-- passid's Fast DDS profiles: localhost-only participants and one profile per topic (README.md). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- shared memory between the components of one host (Fast DDS's default port queue
           of 512 messages: with 4096 and 16 MB segments the recorder and the monitor lost
           bursts of ~270 consecutive samples under load, components/dds/README.md) -->
      <transport_descriptor>
        <transport_id>passid_shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
      </transport_descriptor>
      <!-- UDP bound to the loopback address only: nothing leaves the machine -->
      <transport_descriptor>
        <transport_id>passid_udp_localhost</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
      <!-- The same with 4 MB socket buffers, for the participants that must get every sample
           (the recorder, the monitor: passid_localhost_telemetry). User data travels over UDP
           (components/dds/README.md); with the kernel's default 208 KB a telemetry reader
           descheduled for a few ms beside busy loops lost one datagram of every topic per
           overflow (45 per topic in 10 s, StressLockstep). The kernel caps the request at
           net.core.rmem_max / wmem_max (services/setup.sh raises them to 4 MB). The loop's own
           participants keep the default: a controller stopped for 0.2 s then finds the
           newest ~200 states, not a backlog of every stale one to answer in a burst. -->
      <transport_descriptor>
        <transport_id>passid_udp_localhost_deep</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
      <!-- UDP on every interface, for the multi-host (discovery server) profile -->
      <transport_descriptor>
        <transport_id>passid_udp_any</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Default: shared memory + UDPv4 on 127.0.0.1, unicast discovery to the loopback peers,
         no multicast anywhere (this machine's lo has no multicast flag). -->
    <participant profile_name="passid_localhost" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>passid_shm</transport_id>
          <transport_id>passid_udp_localhost</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <!-- a participant that joins late (a restarted controller) learns of the others
                 from their next announcement: every 200 ms, a restart takes over within
                 ~0.3 s (every 1 s, 0.5-0.7 s in 5 of 20 restarts: TALOS fell meanwhile) -->
            <leaseAnnouncement><nanosec>200000000</nanosec></leaseAnnouncement>
            <initialAnnouncements>
              <count>10</count>
              <period><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>

    <!-- passid_localhost for the recorder and the monitor: its UDP sockets have 4 MB buffers
         (passid_udp_localhost_deep above); everything else is the same. -->
    <participant profile_name="passid_localhost_telemetry">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>passid_shm</transport_id>
          <transport_id>passid_udp_localhost_deep</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <!-- a participant that joins late (a restarted controller) learns of the others
                 from their next announcement: every 200 ms, a restart takes over within
                 ~0.3 s (every 1 s, 0.5-0.7 s in 5 of 20 restarts: TALOS fell meanwhile) -->
            <leaseAnnouncement><nanosec>200000000</nanosec></leaseAnnouncement>
            <initialAnnouncements>
              <count>10</count>
              <period><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>

    <!-- Across hosts: a client of a Fast DDS discovery server (fast-discovery-server, started by
         the launcher); the server's address and port come from the command line
         (option discovery-server, ip:port), which fills the remote server list of this profile.
         UDP only: hosts share no memory (and network namespaces of one machine would otherwise
         talk through /dev/shm past a cut link). -->
    <participant profile_name="passid_discovery_client">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>passid_udp_any</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
            <clientAnnouncementPeriod><nanosec>200000000</nanosec></clientAnnouncementPeriod>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- ===== topics: a data_writer and a data_reader profile each, named after the topic ===== -->

    <!-- robot_description: reliable, transient-local, the last one kept for late joiners -->
    <data_writer profile_name="robot_description">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <!-- a late joiner that missed a sample gets it again within 100 ms, not the default 3 s -->
      <times><heartbeatPeriod><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="robot_description">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_reader>

    <!-- robot_state (1 kHz, plain type). Best-effort: reliability's acknowledgements cost
         ~100 us per round trip here (BM_DdsRoundTrip, components/dds README); the lockstep
         sim re-sends a state whose command does not come, and the controller re-sends the
         command of a re-sent state. The writer keeps a second of history; the controller
         reads the newest. The recorder and the monitor read the reliable batches
         (robot_state_batch, controller_batch) instead.
         Data sharing is off on every topic (passid::dds::Writer and Reader turn it off, the
         profiles do not say it): its notifications take a process-shared mutex of
         the peer, and a process killed while holding one (a SIGKILLed controller, ~1 in 8
         kills) made every process that wrote to it abort ("Interprocess mutex timeout when
         locking", the sim included). The shared-memory transport survives a dead peer; it
         costs ~60 us more per round trip (median 135 us against 75 us). -->
    <data_writer profile_name="robot_state">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="robot_state">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos></topic>
    </data_reader>
    <data_reader profile_name="robot_state_recorder">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    </data_reader>

    <!-- joint_command (1 kHz, plain). No deadline or liveliness QoS on the 1 kHz topics: Fast DDS
         2.9 restarts a timer per sample for each (a wake-up of its event thread), which cost the
         controller's command write 30 us each here; the sim watches its commands itself (the
         real-time deadline, the lockstep stall) (components/dds/README.md, "The 1 kHz path") -->
    <data_writer profile_name="joint_command">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="joint_command">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos></topic>
    </data_reader>
    <data_reader profile_name="joint_command_recorder">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    </data_reader>

    <!-- references: a plan in parts, all kept for late joiners -->
    <data_writer profile_name="references">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <!-- a late joiner that missed a sample gets it again within 100 ms, not the default 3 s -->
      <times><heartbeatPeriod><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="references">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
    </data_reader>

    <!-- telemetry (tank_state, controller_status): best-effort, a second of history. -->
    <data_writer profile_name="telemetry">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="telemetry">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_reader>
    <data_reader profile_name="telemetry_recorder">
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos></topic>
    </data_reader>

    <!-- robot_state_batch, controller_batch (100 Hz, 10 cycles each): reliable, so a reader that
         was descheduled gets what it missed repaired instead of lost; keep-last 200 (2 s): the
         writer never blocks the loop, a reader 2 s behind loses the oldest (counted by the
         batches' first_index); synchronous: one send per batch and reader, from the loop -->
    <data_writer profile_name="telemetry_batch">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>200</depth></historyQos></topic>
      <times><heartbeatPeriod><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="telemetry_batch">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>200</depth></historyQos></topic>
    </data_reader>

    <!-- passivity_report: reliable -->
    <data_writer profile_name="passivity_report">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="passivity_report">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
    </data_reader>

    <!-- parameter_request: reliable, volatile, keep-all within 256 samples: a request is never
         overwritten before it is acknowledged; a full history holds the writer back (its write
         waits up to 100 ms, then fails and the tool says so) instead of dropping a request -->
    <data_writer profile_name="parameter_request">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
          <allocated_samples>32</allocated_samples>
        </resourceLimitsQos>
      </topic>
    </data_writer>
    <data_reader profile_name="parameter_request">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
          <allocated_samples>32</allocated_samples>
        </resourceLimitsQos>
      </topic>
    </data_reader>

    <!-- parameter_verdict: one answer per request; unkeyed, volatile, reliable, keep-last 1024
         (never blocks the control loop that writes it; a verdict is lost only to a requester
         that has not acknowledged the 1024 written after it) -->
    <data_writer profile_name="parameter_verdict">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <times><heartbeatPeriod><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="parameter_verdict">
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
    </data_reader>

    <!-- parameter_event: keyed by (component, name); the last event of each kept for late joiners -->
    <data_writer profile_name="parameter_event">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <!-- one instance per (component, name): Fast DDS keeps only 10 by default -->
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1024</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <!-- a late joiner that missed a sample gets it again within 100 ms, not the default 3 s -->
      <times><heartbeatPeriod><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="parameter_event">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <!-- one instance per (component, name): Fast DDS keeps only 10 by default -->
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1024</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
    </data_reader>

    <!-- events: reliable, transient-local, a history for late joiners -->
    <data_writer profile_name="events">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos></topic>
      <!-- a late joiner that missed a sample gets it again within 100 ms, not the default 3 s -->
      <times><heartbeatPeriod><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="events">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos></topic>
    </data_reader>
  </profiles>
</dds>
