# The C program using the gstdivertrack-1.0 library (the shell and Python examples need no
# build); tests/pipeline runs both programs.
diver_track_c = executable('diver_track', 'c/diver_track.c',
  dependencies : [gstdivertrack_dep])
