#include "reference/ambient_accessibility.hpp"

#include "reference/sampling.hpp"

namespace antumbra::reference {

float ambient_accessibility(const RayQueries& rays, const SurfaceHit& hit, int sample_count, double radius,
                            uint64_t stream, RayCounts& counts) {
    const int k = strata_per_side(sample_count);
    glm::dvec3 tangent, bitangent;
    orthonormal_frame(hit.normal, tangent, bitangent);
    Random random(stream);
    int open = 0;
    for (int j = 0; j < k; ++j) {
        for (int i = 0; i < k; ++i) {
            // Cosine-weighted directions make the estimator a plain average of V_r: the
            // cos(theta) / pi of the definition is the sampling density itself.
            const glm::dvec3 local = cosine_hemisphere(jittered_point(i, j, k, random));
            const glm::dvec3 direction = local.x * tangent + local.y * bitangent + local.z * hit.normal;
            ++counts.ambient;
            if (!rays.blocked_along(hit.ray_start, direction, radius, EmbreeScene::kMaskSeen)) ++open;
        }
    }
    return float(double(open) / (k * k));
}

}  // namespace antumbra::reference
