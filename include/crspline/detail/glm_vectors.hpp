/// @file
/// @brief The GLM vector templates crspline uses, for every supported dimension.
#pragma once

// GLM has no <glm/vec1.hpp>: the one-component vector comes from ext/.
#include <glm/ext/vector_double1.hpp>
#include <glm/ext/vector_float1.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
