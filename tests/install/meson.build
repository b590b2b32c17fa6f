# `meson install` and `meson devenv` as users run them (suite install).
meson_prog = find_program('meson')
gi_typelib_dir = gir_dep.found() ? gir_dep.get_variable('typelibdir') : ''
python_gi_arg = python_gi_found ? [python_gi.full_path()] : []
install_depends = [gstdivertrack_plugin, gstdivertrack_lib] + (gir_dep.found() ? [gstdivertrack_gir] : [])

test('install', find_program('bash'),
  args : [files('check_install.sh'), meson_prog.full_path(), meson.project_build_root(),
          meson.project_source_root(), get_option('prefix'), get_option('libdir'),
          get_option('includedir'), get_option('datadir'), gst_plugins_system_dir,
          gi_typelib_dir] + python_gi_arg,
  suite : ['install', 'interpreted'], timeout : 300, depends : install_depends)

test('devenv', find_program('bash'),
  args : [files('check_devenv.sh'), meson_prog.full_path(), meson.project_build_root(),
          meson.project_source_root()] + python_gi_arg,
  suite : ['install', 'interpreted'], timeout : 300, depends : install_depends)
