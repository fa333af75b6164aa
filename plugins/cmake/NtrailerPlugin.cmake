# The plugin author's CMake helper. One line per plugin:
#   ntrailer_add_tracker(NAME source.cpp...)     -> libntrailer_tracker_NAME.so
#   ntrailer_add_estimator(NAME source.cpp...)   -> libntrailer_estimator_NAME.so
#   ntrailer_add_plugin(KIND NAME source.cpp...) -> libntrailer_KIND_NAME.so (any kind)
# The library is a MODULE with hidden visibility (only the handshake and descriptor aliases are
# exported), written to NTRAILER_PLUGIN_OUTPUT_DIR (default: <build>/plugins) and installed to
# NTRAILER_PLUGIN_INSTALL_DIR (default: <libdir>/ntrailer/plugins).
include_guard(GLOBAL)
include(GNUInstallDirs)

function(ntrailer_add_plugin kind name)
  if(NOT kind MATCHES "^[a-z0-9_]+$" OR NOT name MATCHES "^[a-z0-9_]+$")
    message(FATAL_ERROR "ntrailer_add_plugin(${kind} ${name}): kind and name must be of [a-z0-9_]")
  endif()
  if(NOT ARGN)
    message(FATAL_ERROR "ntrailer_add_${kind}(${name}): no source files")
  endif()
  set(target ntrailer_${kind}_${name})
  add_library(${target} MODULE ${ARGN})
  if(TARGET ntrailer::sdk)
    target_link_libraries(${target} PRIVATE ntrailer::sdk)
  else()
    message(FATAL_ERROR "ntrailer_add_${kind}: ntrailer::sdk not found (find_package(ntrailer CONFIG))")
  endif()
  if(NOT NTRAILER_PLUGIN_OUTPUT_DIR)
    set(NTRAILER_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
  endif()
  if(NOT NTRAILER_PLUGIN_INSTALL_DIR)
    set(NTRAILER_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/ntrailer/plugins)
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX "lib" OUTPUT_NAME ${target}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${NTRAILER_PLUGIN_OUTPUT_DIR})
  install(TARGETS ${target} LIBRARY DESTINATION ${NTRAILER_PLUGIN_INSTALL_DIR})
  set_property(GLOBAL APPEND PROPERTY NTRAILER_${kind}_PLUGINS ${target})
endfunction()

function(ntrailer_add_tracker name)
  ntrailer_add_plugin(tracker ${name} ${ARGN})
endfunction()

function(ntrailer_add_estimator name)
  ntrailer_add_plugin(estimator ${name} ${ARGN})
endfunction()
