/// @file
/// @brief `crspline::Cursor`: where the last query of a sequence fell, so that the next one
/// near it finds its segment without a lookup (playback, stepping along a curve).
#pragma once

#include <cstddef>

#include "config.hpp"

CRSPLINE_NAMESPACE_BEGIN

/// @brief The segment the last query with this cursor fell in.
///
/// Pass the same cursor to consecutive calls (`position(x, cursor)`,
/// `derivative<k>(x, cursor)`, `RotationCurve::orientation(x, cursor)`): a
/// parameter in the cursor's segment or in a neighbouring one is found in O(1)
/// without the lookup; any other goes through the lookup, as without a cursor.
/// Results are identical to the calls without one, for parameters in any
/// order. A cursor holds no reference to a curve: one default-constructed
/// cursor per curve and playback thread; a cursor used with another curve
/// only costs a lookup.
struct Cursor {
  /// @brief The segment of the last query inside the domain (0 to begin with).
  std::size_t segment = 0;
};

CRSPLINE_NAMESPACE_END
