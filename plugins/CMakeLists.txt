# libntrailer_plugins: finding, loading (Boost.DLL), handshake and instantiation of plugins.
add_library(ntrailer_plugins SHARED src/plugin_registry.cpp src/elf_check.cpp)
add_library(ntrailer::plugins ALIAS ntrailer_plugins)
target_link_options(ntrailer_plugins PRIVATE ${NTRAILER_SHARED_LINK_OPTIONS})  # start-up: CMakeLists.txt
target_include_directories(ntrailer_plugins PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ntrailer_plugins PUBLIC ntrailer_core ${CMAKE_DL_LIBS})
# Boost.DLL on C++17's std::filesystem: no libboost_filesystem (and its static constructor) in any
# process (start-up: docs/performance.md, "Tenth session: Boost.DLL on std::filesystem"). PUBLIC
# because the registry's header holds a boost::dll::shared_library, whose path type the define picks.
target_compile_definitions(ntrailer_plugins PUBLIC BOOST_DLL_USE_STD_FS)
set_target_properties(ntrailer_plugins PROPERTIES EXPORT_NAME plugins)

# What a plugin compiles against: the core headers and the SDK header (no loader).
add_library(ntrailer_sdk INTERFACE)
add_library(ntrailer::sdk ALIAS ntrailer_sdk)
target_include_directories(ntrailer_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ntrailer_sdk INTERFACE ntrailer_core)
target_compile_definitions(ntrailer_sdk INTERFACE BOOST_DLL_USE_STD_FS)  # boost/dll/alias.hpp: as above
set_target_properties(ntrailer_sdk PROPERTIES EXPORT_NAME sdk)
# Lane laws (LaneTrackerPlugin, LaneEstimatorPlugin) return Lane4 from always-inlined helpers in
# plugins built without AVX: GCC's note that such a return would change the ABI does not apply.
target_compile_options(ntrailer_sdk INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)

install(TARGETS ntrailer_plugins ntrailer_sdk EXPORT ntrailerTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The installed SDK package: find_package(ntrailer CONFIG).
include(CMakePackageConfigHelpers)
set(NTRAILER_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ntrailer)
set(NTRAILER_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/ntrailer/plugins)
install(DIRECTORY DESTINATION ${NTRAILER_INSTALL_PLUGIN_DIR})
configure_package_config_file(cmake/ntrailerConfig.cmake.in ${PROJECT_BINARY_DIR}/ntrailerConfig.cmake
  INSTALL_DESTINATION ${NTRAILER_INSTALL_CMAKE_DIR}
  PATH_VARS NTRAILER_INSTALL_PLUGIN_DIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ntrailerConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(EXPORT ntrailerTargets NAMESPACE ntrailer:: DESTINATION ${NTRAILER_INSTALL_CMAKE_DIR})
install(FILES ${PROJECT_BINARY_DIR}/ntrailerConfig.cmake ${PROJECT_BINARY_DIR}/ntrailerConfigVersion.cmake
              cmake/NtrailerPlugin.cmake DESTINATION ${NTRAILER_INSTALL_CMAKE_DIR})
