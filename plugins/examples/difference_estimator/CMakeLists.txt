# An out-of-tree β̇ estimator plugin, built against an installed ntrailer SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/ntrailer/install && cmake --build build && ctest --test-dir build
#   ntrailer run sim.yaml --plugin-path build/plugins --set 'controller.estimators={plugin: difference}'
cmake_minimum_required(VERSION 3.20)
project(difference_estimator LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(ntrailer 0.1 CONFIG REQUIRED)

ntrailer_add_estimator(difference difference.cpp)

# The installed conformance suite, with the accuracy this estimator declares (the suite has no
# model of it): error h/2 max|f''| + h^2/6 max|f'''| on the suite's windows at h = 1 ms, i.e.
# sin t: 5.0e-4; the polynomial t^4 - 5t^2 + 2t on [3, 6] s: 0.2110; the ramp: rounding only;
# sin t with periods up to 1.5 ms: 7.5e-4; and first order in h.
enable_testing()
add_test(NAME conformance.estimator.difference
         COMMAND ${NTRAILER_ESTIMATOR_CONFORMANCE} --plugin $<TARGET_FILE:ntrailer_estimator_difference>
                 --max-error sine=5.1e-4 --max-error polynomial=0.212 --max-error ramp=1e-9
                 --max-error variable_period=7.6e-4 --order 1)
