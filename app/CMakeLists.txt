# The application layer, above libntrailer_core and libntrailer_plugins (docs/architecture.md):
#   config   strict YAML view, the config schema, instantiation of a run from a config
#   results  the files of one run (config.yaml, timeseries.csv, summary.json)
#   batch    many runs in worker processes: crash isolation, resume, result records
#   commands the `ntrailer` executable, one file per command
add_subdirectory(config)
add_subdirectory(results)
add_subdirectory(batch)
add_subdirectory(commands)
