# The API examples (examples/README.md). Built with the project, not
# installed; each also runs as a test and ends with "N passed, N failed".
ex_root = meson.project_source_root()

api_model = executable('api_model', 'api_model.c',
  dependencies : isotune_dep, install : false)
api_spec = executable('api_spec', 'api_spec.c',
  dependencies : isotune_dep, install : false)

# api_model cross-checks its hand-built model against the spec file.
test('example-api-model', api_model,
  args : [ex_root / 'problems/kaman1968/case01.yaml'], suite : 'examples')
# An aircraft spec, then a bench spec (the other branch of api_spec).
test('example-api-spec', api_spec,
  args : [ex_root / 'problems/kaman1968/case01.yaml'], suite : 'examples')
test('example-api-spec', api_spec,
  args : [ex_root / 'problems/iris/bo105-bench.yaml'], suite : 'examples')
