// The plugin author's header: the built-in kinds (tracker, estimator, reference) and the optional
// capabilities they may declare. See ntrailer/kinds/tracker.hpp and ntrailer/kinds/estimator.hpp
// for what a plugin class declares, ntrailer/plugin_sdk.hpp for the kind-independent part, and
// docs/plugins.md.
#pragma once

#include "ntrailer/capabilities/outer_law.hpp"
#include "ntrailer/kinds/estimator.hpp"
#include "ntrailer/kinds/reference.hpp"
#include "ntrailer/kinds/tracker.hpp"
