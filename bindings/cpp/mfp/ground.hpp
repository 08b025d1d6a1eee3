// mfp C++ binding: the reference ground (mfp_ground), owned.
#ifndef MFP_CPP_GROUND_HPP
#define MFP_CPP_GROUND_HPP

#include <utility>
#include <vector>

#include "error.hpp"
#include "values.hpp"

namespace mfp {

// The library's deterministic ray caster over planes, boxes, heightfields and triangle meshes (see
// mfp_ground_* in mfp.h). Move-only; destroyed with the object. A Context built on a Ground (see
// Context) reads it at every step, so the Ground must outlive that Context.
class Ground {
public:
    // allocator: NULL for malloc/free; copied by the library.
    explicit Ground(const mfp_allocator *allocator = nullptr) {
        detail::check(mfp_ground_create(allocator, &ground_), "mfp_ground_create");
    }
    ~Ground() { mfp_ground_destroy(ground_); }
    Ground(Ground &&other) noexcept : ground_(std::exchange(other.ground_, nullptr)) {}
    Ground &operator=(Ground &&other) noexcept {
        if (this != &other) {
            mfp_ground_destroy(ground_);
            ground_ = std::exchange(other.ground_, nullptr);
        }
        return *this;
    }
    Ground(const Ground &) = delete;
    Ground &operator=(const Ground &) = delete;

    // Each add copies its input and returns *this, so shapes chain. layer: 0..31.
    Ground &add_plane(const mfp_vec3 &point, const mfp_vec3 &normal, int32_t layer = 0) {
        detail::check(mfp_ground_add_plane(ground_, point, normal, layer), "mfp_ground_add_plane");
        return *this;
    }
    Ground &add_box(const mfp_vec3 &center, const mfp_vec3 &half_extents, const mfp_quat &rotation = Quat(),
                    int32_t layer = 0) {
        detail::check(mfp_ground_add_box(ground_, center, half_extents, rotation, layer), "mfp_ground_add_box");
        return *this;
    }
    // heights: columns * rows values, row by row (see mfp_ground_add_heightfield).
    Ground &add_heightfield(const mfp_vec3 &origin, Fixed cell_size, int32_t columns, int32_t rows,
                            const std::vector<mfp_fixed> &heights, int32_t layer = 0) {
        if (heights.size() != size_t(columns) * size_t(rows) || columns < 0 || rows < 0)
            throw Error(MFP_ERR_INVALID_ARG, "mfp_ground_add_heightfield");
        detail::check(mfp_ground_add_heightfield(ground_, origin, cell_size.raw(), columns, rows, heights.data(), layer),
                      "mfp_ground_add_heightfield");
        return *this;
    }
    // indices: three per triangle, into vertices.
    Ground &add_triangles(const std::vector<mfp_vec3> &vertices, const std::vector<int32_t> &indices,
                          int32_t layer = 0) {
        detail::check(mfp_ground_add_triangles(ground_, vertices.data(), int32_t(vertices.size()), indices.data(),
                                               int32_t(indices.size()), layer),
                      "mfp_ground_add_triangles");
        return *this;
    }

    // Casts rays itself (what a Context built on this Ground does every step).
    void raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count) const {
        if (mfp_ground_raycast(rays, hits, count, ground_) != 0) throw Error(MFP_ERR_INVALID_ARG, "mfp_ground_raycast");
    }

    mfp_ground *get() const noexcept { return ground_; }  // NULL once moved from

private:
    mfp_ground *ground_ = nullptr;
};

}  // namespace mfp

#endif
