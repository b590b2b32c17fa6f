# control/: servo commands, the JSON-lines record, UDP and MAVLink encoding (and decoding, for a
# simulated vehicle), and the failsafe and reopen policies of the control sink.
divertrack_control_sources = files(
  'command_datagram.cpp',
  'failsafe.cpp',
  'line_output.cpp',
  'mavlink_encoder.cpp',
  'reopen_backoff.cpp',
  'servo_controller.cpp',
  'track_record.cpp',
  'udp_opener.cpp',
  'udp_receiver.cpp',
  'udp_sender.cpp',
)
# thread_dep: udp_opener's detached lookup thread.
divertrack_areas += [['control', divertrack_control_sources, [thread_dep]]]
