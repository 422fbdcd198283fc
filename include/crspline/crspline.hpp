/// @file
/// @brief The umbrella header: every public crspline header.
#pragma once

#include "akima.hpp"              // IWYU pragma: export
#include "catmull_rom_curve.hpp"  // IWYU pragma: export
#include "channels.hpp"           // IWYU pragma: export
#include "concepts.hpp"           // IWYU pragma: export
#include "config.hpp"             // IWYU pragma: export
#include "cubic_spline.hpp"       // IWYU pragma: export
#include "cursor.hpp"             // IWYU pragma: export
#include "error.hpp"              // IWYU pragma: export
#include "fit.hpp"                // IWYU pragma: export
#include "frames.hpp"             // IWYU pragma: export
#include "hermite_curve.hpp"      // IWYU pragma: export
#include "hermite_segment.hpp"    // IWYU pragma: export
#include "kochanek_bartels.hpp"   // IWYU pragma: export
#include "measured.hpp"           // IWYU pragma: export
#include "options.hpp"            // IWYU pragma: export
#include "path_orientation.hpp"   // IWYU pragma: export
#include "pchip.hpp"              // IWYU pragma: export
#include "rotation_curve.hpp"     // IWYU pragma: export
#include "rotation_sampler.hpp"   // IWYU pragma: export
#include "timing.hpp"             // IWYU pragma: export
#include "version.hpp"            // IWYU pragma: export
