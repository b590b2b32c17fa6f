# control/: servo commands, the JSON-lines record, UDP and MAVLink encoding, and the
# failsafe and reopen policies of the control sink.
divertrack_control_sources = files(
  'failsafe.cpp',
  'line_output.cpp',
  'mavlink_encoder.cpp',
  'reopen_backoff.cpp',
  'servo_controller.cpp',
  'track_record.cpp',
  'udp_opener.cpp',
  'udp_sender.cpp',
)
divertrack_sources += divertrack_control_sources
divertrack_control = static_library('divertrack-control', divertrack_control_sources,
  include_directories : divertrack_inc,
  dependencies : [thread_dep],  # udp_opener's detached lookup thread
  override_options : ['optimization=3'],
  pic : true,
)
divertrack_area_libs = [divertrack_control] + divertrack_area_libs  # dependents link first
