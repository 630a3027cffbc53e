#pragma once
// twodof/runtime.hpp -- the runtime layer: one include for all of its headers (one header per concept
// under twodof/runtime/).  Header-only, C++17, no heap, no exceptions, no RTTI, no Eigen.
#include "twodof/runtime/fixed_point.hpp"
#include "twodof/runtime/status.hpp"
#include "twodof/runtime/shadow_set.hpp"
#include "twodof/runtime/pid2.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/anti_windup.hpp"
#include "twodof/runtime/smith.hpp"
#include "twodof/runtime/smith_rst.hpp"
#include "twodof/runtime/switching_pi.hpp"
