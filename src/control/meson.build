# control/: servo commands, the JSON-lines record, UDP and MAVLink encoding.
divertrack_control_sources = files(
  'mavlink_encoder.cpp',
  'servo_controller.cpp',
  'track_record.cpp',
  'udp_sender.cpp',
)
divertrack_sources += divertrack_control_sources
divertrack_control = static_library('divertrack-control', divertrack_control_sources,
  include_directories : divertrack_inc,
  dependencies : [],
  override_options : ['optimization=3'],
  pic : true,
)
divertrack_area_libs = [divertrack_control] + divertrack_area_libs  # dependents link first
