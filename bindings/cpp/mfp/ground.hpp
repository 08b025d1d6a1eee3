// mfp C++ binding: the reference ground (mfp_ground), shared by the Ground object and the contexts
// that cast into it.
#ifndef MFP_CPP_GROUND_HPP
#define MFP_CPP_GROUND_HPP

#include <memory>
#include <utility>
#include <vector>

#include "result.hpp"
#include "values.hpp"

namespace mfp {

// The library's deterministic ray (and sphere) caster over planes, boxes, heightfields and triangle meshes (see
// mfp_ground_* in mfp.h). Move-only. A Context built on a Ground shares it (see Context), so the
// C ground is destroyed only when the Ground object and every context casting into it are gone:
// destruction order does not matter, and a temporary Ground is safe to build a Context on. Shapes
// added later are seen by those contexts too.
class Ground {
public:
    // allocator: NULL for malloc/free; copied by the library. MFP_ERR_NO_MEMORY when it fails.
    static Result<Ground> try_create(const mfp_allocator *allocator = nullptr) {
        mfp_ground *ground = nullptr;
        const mfp_status status = mfp_ground_create(allocator, &ground);
        if (status != MFP_OK) return Result<Ground>::failure(status, "mfp_ground_create");
        return Ground(std::shared_ptr<mfp_ground>(ground, &mfp_ground_destroy));
    }

    Ground(Ground &&other) noexcept = default;
    Ground &operator=(Ground &&other) noexcept = default;
    Ground(const Ground &) = delete;
    Ground &operator=(const Ground &) = delete;

    // Each add copies its input. layer: 0..31.
    Status try_add_plane(const mfp_vec3 &point, const mfp_vec3 &normal, int32_t layer = 0) {
        return Status(mfp_ground_add_plane(get(), point, normal, layer), "mfp_ground_add_plane");
    }
    Status try_add_box(const mfp_vec3 &center, const mfp_vec3 &half_extents, const mfp_quat &rotation = Quat(),
                       int32_t layer = 0) {
        return Status(mfp_ground_add_box(get(), center, half_extents, rotation, layer), "mfp_ground_add_box");
    }
    // heights: columns * rows values, row by row (see mfp_ground_add_heightfield).
    Status try_add_heightfield(const mfp_vec3 &origin, Fixed cell_size, int32_t columns, int32_t rows,
                               const std::vector<mfp_fixed> &heights, int32_t layer = 0) {
        if (heights.size() != size_t(columns) * size_t(rows) || columns < 0 || rows < 0)
            return Status(MFP_ERR_INVALID_ARG, "mfp_ground_add_heightfield");
        return Status(mfp_ground_add_heightfield(get(), origin, cell_size.raw(), columns, rows, heights.data(), layer),
                      "mfp_ground_add_heightfield");
    }
    // indices: three per triangle, into vertices.
    Status try_add_triangles(const std::vector<mfp_vec3> &vertices, const std::vector<int32_t> &indices,
                             int32_t layer = 0) {
        return Status(mfp_ground_add_triangles(get(), vertices.data(), int32_t(vertices.size()), indices.data(),
                                               int32_t(indices.size()), layer),
                      "mfp_ground_add_triangles");
    }

    // Shapes are numbered in the order they were added, from 0, whatever their kind.
    // The velocity (m/s, each component within +-MFP_MAX_LENGTH) hits on the shape report as
    // mfp_hit::surface_velocity: a moving platform. It does not move the shape (try_move_shape does);
    // every shape starts at 0. MFP_ERR_INVALID_ARG for no such shape, MFP_ERR_RANGE; nothing changes.
    Status try_set_velocity(int32_t shape, const mfp_vec3 &velocity) {
        return Status(mfp_ground_set_velocity(get(), shape, velocity), "mfp_ground_set_velocity");
    }
    // Moves the shape by delta (tools and tests that animate a platform). MFP_ERR_RANGE, the shape
    // unmoved, when any of its points would leave +-MFP_MAX_COORDINATE.
    Status try_move_shape(int32_t shape, const mfp_vec3 &delta) {
        return Status(mfp_ground_move_shape(get(), shape, delta), "mfp_ground_move_shape");
    }

    // Casts rays itself (what a Context built on this Ground does every step); hits[i] for rays[i].
    // A ray with radius > 0 sweeps a sphere.
    Status try_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count) const {
        return Status(mfp_ground_raycast(rays, hits, count, get()) == 0 ? MFP_OK : MFP_ERR_INVALID_ARG,
                      "mfp_ground_raycast");
    }

#if MFP_CPP_EXCEPTIONS
    // The throwing forms: each is its try_ twin, throwing Error on failure (nothing changed).
    explicit Ground(const mfp_allocator *allocator = nullptr) : Ground(try_create(allocator).value()) {}
    // The adds return *this, so shapes chain.
    Ground &add_plane(const mfp_vec3 &point, const mfp_vec3 &normal, int32_t layer = 0) {
        return try_add_plane(point, normal, layer).value(), *this;
    }
    Ground &add_box(const mfp_vec3 &center, const mfp_vec3 &half_extents, const mfp_quat &rotation = Quat(),
                    int32_t layer = 0) {
        return try_add_box(center, half_extents, rotation, layer).value(), *this;
    }
    Ground &add_heightfield(const mfp_vec3 &origin, Fixed cell_size, int32_t columns, int32_t rows,
                            const std::vector<mfp_fixed> &heights, int32_t layer = 0) {
        return try_add_heightfield(origin, cell_size, columns, rows, heights, layer).value(), *this;
    }
    Ground &add_triangles(const std::vector<mfp_vec3> &vertices, const std::vector<int32_t> &indices,
                          int32_t layer = 0) {
        return try_add_triangles(vertices, indices, layer).value(), *this;
    }
    Ground &set_velocity(int32_t shape, const mfp_vec3 &velocity) {
        return try_set_velocity(shape, velocity).value(), *this;
    }
    Ground &move_shape(int32_t shape, const mfp_vec3 &delta) { return try_move_shape(shape, delta).value(), *this; }
    void raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count) const { try_raycast(rays, hits, count).value(); }
#endif

    mfp_ground *get() const noexcept { return ground_.get(); }  // NULL once moved from

private:
    friend class Context;

    explicit Ground(std::shared_ptr<mfp_ground> ground) noexcept : ground_(std::move(ground)) {}

    std::shared_ptr<mfp_ground> ground_;  // shared with the contexts built on this Ground
};

}  // namespace mfp

#endif
