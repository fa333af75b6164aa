# Reference generators (plugin kind "reference", docs/references.md), one plugin each.
ntrailer_add_plugin(reference unicycle unicycle/unicycle.cpp)
ntrailer_add_plugin(reference waypoints waypoints/waypoints.cpp)
ntrailer_add_plugin(reference csv csv/csv.cpp)
