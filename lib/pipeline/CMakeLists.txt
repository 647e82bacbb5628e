# The bundled pipeline: a description (regress/manifest.h Pipeline, data/pipeline.toml) of the
# tool runs that take the recordings to the documents and the header, run as child processes.
valvemap_add_library(NAME pipeline
  SOURCES pipeline_run.cc
  DEPS valvemap::base valvemap::regress)

valvemap_add_test(NAME pipeline_test
  SOURCES test/pipeline_run_test.cc
  DEPS valvemap::pipeline)
