// The ray-traced reference of antumbra in one include.
// Definitions: docs/accuracy.md.
#ifndef ANTUMBRA_REFERENCE_REFERENCE_HPP
#define ANTUMBRA_REFERENCE_REFERENCE_HPP

#include "reference/camera.hpp"
#include "reference/images.hpp"
#include "reference/scene.hpp"
#include "reference/settings.hpp"
#include "reference/tracer.hpp"

#endif
