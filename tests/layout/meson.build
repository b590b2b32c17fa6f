# src/'s shape (docs/architecture.md): area folders, area-path includes, the layering.
test('layers', find_program('python3'),
  args : [files('check_layers.py'), meson.project_source_root() / 'src'],
  suite : ['core', 'interpreted'], timeout : 60)
