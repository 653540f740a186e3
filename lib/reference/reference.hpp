// The ray-traced reference of antumbra in one include: the tracer, the metrics that
// compare a technique with it, the error images and the on-disk result cache.
// Definitions: docs/accuracy.md.
#ifndef ANTUMBRA_REFERENCE_REFERENCE_HPP
#define ANTUMBRA_REFERENCE_REFERENCE_HPP

#include "reference/camera.hpp"
#include "reference/error_images.hpp"
#include "reference/halo_metric.hpp"
#include "reference/images.hpp"
#include "reference/metrics.hpp"
#include "reference/result_cache.hpp"
#include "reference/scene.hpp"
#include "reference/settings.hpp"
#include "reference/tracer.hpp"

#endif
