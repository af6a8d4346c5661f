// The tree of every ray breadth-first glass tracing traces (glass_wavefront.hpp), one array
// per field, so that a packet writes its rays' light and links a register at a time, and the
// colours are added up from the leaves as chapter 09's recursion adds them. docs/10-fast.md,
// "Glass".
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "chapters/10_fast/lanes3.hpp"

namespace raystep::fast {

//! region ray_tree
// Every ray traced, numbered, one array per field. A ray's colour is first its own light (the
// light at its surface, or the background), of which it keeps a share (1 - k behind a mirror,
// (1 - tau)(1 - k) on glass, 1 elsewhere), and once its children are done, chapter 09's sum for
// the whole subtree:
//     colour = keeps * own + share[0] * reflected child + share[1] * transmitted child,
// times the Beer-Lambert share its medium lets through (1 where it absorbs nothing, which
// changes no bit). Children are made after their parent, at the next depth, and a depth's rays
// are numbered in the order its queue holds them: a packet's lanes are rays first, first + 1,
// ..., so what a packet writes is one masked store per field.
struct RayTree {
    std::array<std::vector<float>, 3> colour, absorbed;  // red, green, blue
    std::array<std::vector<float>, 2> share;             // reflected, transmitted
    std::vector<float> keeps;                            // the share of its own light it keeps
    std::array<std::vector<std::int32_t>, 2> child;      // -1: not traced

    std::size_t size() const { return size_; }
    void clear() { size_ = 0, depth_starts_.clear(); }

    // The rays of the next depth start here (the first depth's at 0).
    void begin_depth() { depth_starts_.push_back(size_); }

    // Room for n new rays; returns the first one's number. Every field keeps a register's lanes
    // past the last ray, for whole-register loads and stores (a store writes back what it read
    // in the lanes it does not set).
    std::int32_t grow(std::size_t n)
    {
        const std::size_t first = size_, end = size_ + n + kLanes;
        if (colour[0].size() < end) {
            const std::size_t room = std::max(end, 2 * colour[0].size());
            for (auto* f : {&colour[0], &colour[1], &colour[2], &absorbed[0], &absorbed[1],
                            &absorbed[2], &share[0], &share[1], &keeps})
                f->resize(room);
            child[0].resize(room), child[1].resize(room);
        }
        size_ += n;
        return static_cast<std::int32_t>(first);
    }

    // Rays first .. first + kLanes - 1, in the lanes of m, as they start to be traced: no
    // children, nothing absorbed, all their own light kept.
    void start(std::int32_t first, maskv m)
    {
        for (auto& f : absorbed) store(f, first, m, simd::splat(1.0f));
        store(keeps, first, m, simd::splat(1.0f));
        for (auto& f : child) store(f, first, m, simd::splat_int(-1));
    }

    // Rays first .. first + kLanes - 1, in the lanes of m: their own light, and their links to
    // the children they send on (branch 0: reflected, 1: transmitted) with those children's shares.
    void set_colour(std::int32_t first, maskv m, const V3& c)
    {
        store(colour[0], first, m, c.x), store(colour[1], first, m, c.y), store(colour[2], first, m, c.z);
    }
    void set_keeps(std::int32_t first, maskv m, floatv k) { store(keeps, first, m, k); }
    // Adds `light` to the colours of rays `at`, in the lanes of m (no two of them the same ray):
    // a light's share, reaching rays a shadow packet gathered from several packets.
    void add_light(intv at, maskv m, const V3& light)
    {
        const intv i = simd::select(m, at, simd::splat_int(0));
        for (std::size_t k = 0; k < 3; ++k) {
            const floatv sum = simd::gather(colour[k].data(), i) + (k == 0 ? light.x : k == 1 ? light.y : light.z);
            simd::scatter(colour[k].data(), i, m, sum);
        }
    }
    void link(std::int32_t first, maskv m, int branch, intv children, floatv shares)
    {
        const auto b = static_cast<std::size_t>(branch);
        store(child[b], first, m, children), store(share[b], first, m, shares);
    }
    void set_absorbed(std::int32_t ray, const vec3& kept)
    {
        const auto i = static_cast<std::size_t>(ray);
        absorbed[0][i] = kept.x, absorbed[1][i] = kept.y, absorbed[2][i] = kept.z;
    }
    // The colours of rays first .. first + kLanes - 1.
    V3 colours(std::int32_t first) const
    {
        return {load(colour[0], first), load(colour[1], first), load(colour[2], first)};
    }

    // Every ray's subtree summed, from the deepest depth back to the first, kLanes rays at a
    // time: a depth's children are all at the next, finished before their parents read them,
    // and each lane's sums are chapter 09's, in its order.
    void add_up()
    {
        for (std::size_t d = depth_starts_.size(); d-- > 0;) {
            const std::size_t begin = depth_starts_[d], end = d + 1 < depth_starts_.size() ? depth_starts_[d + 1] : size_;
            for (std::size_t i = begin; i < end; i += kLanes) {
                const auto first = static_cast<std::int32_t>(i);
                const std::size_t n = std::min<std::size_t>(kLanes, end - i);
                const maskv live = simd::from_bitmask(n == kLanes ? simd::kAllLanes : (1u << n) - 1u);
                V3 sum = colours(first) * load(keeps, first);
                for (std::size_t k = 0; k < 2; ++k) {
                    const intv c = load(child[k], first);
                    const maskv traced = live & simd::ge(c, 0);
                    if (!simd::any(traced)) continue;
                    const floatv s = load(share[k], first);
                    sum = select(traced, sum + s * children(c, traced), sum);
                }
                const V3 kept{load(absorbed[0], first), load(absorbed[1], first), load(absorbed[2], first)};
                set_colour(first, live, sum * kept);
            }
        }
    }
    std::size_t bytes() const
    {
        return colour[0].capacity() * (9 * sizeof(float) + 2 * sizeof(std::int32_t)) +
               depth_starts_.capacity() * sizeof(std::size_t);
    }

private:
    // The colours of children c in the lanes of `traced`. A packet numbers the children it sends
    // on one branch consecutively, in lane order (glass_wavefront.hpp's send_on), so where these
    // 16 rays were one packet the children are one run: a load and an expand. Where they were
    // not (a row whose end is not a packet's shifts the blocks), a gather per colour.
    V3 children(intv c, maskv traced) const
    {
        const std::int32_t run = c[std::countr_zero(simd::movemask(traced))];
        if (!simd::any(traced & simd::ne(c, simd::splat_int(run) + simd::expand(traced, simd::lane_numbers()))))
            return {simd::expand(traced, load(colour[0], run)), simd::expand(traced, load(colour[1], run)),
                    simd::expand(traced, load(colour[2], run))};
        const intv at = simd::select(traced, c, simd::splat_int(0));
        return {simd::gather(colour[0].data(), at), simd::gather(colour[1].data(), at),
                simd::gather(colour[2].data(), at)};
    }

    template <typename T, typename V>
    static void store(std::vector<T>& field, std::int32_t first, maskv m, V v)
    {
        T* at = &field[static_cast<std::size_t>(first)];
        V old;
        std::memcpy(&old, at, sizeof old);
        old = simd::select(m, v, old);
        std::memcpy(at, &old, sizeof old);
    }
    template <typename V, typename T>
    static V load(const std::vector<T>& field, std::int32_t first)
    {
        V v;
        std::memcpy(&v, &field[static_cast<std::size_t>(first)], sizeof v);
        return v;
    }
    static floatv load(const std::vector<float>& field, std::int32_t first) { return load<floatv>(field, first); }
    static intv load(const std::vector<std::int32_t>& field, std::int32_t first) { return load<intv>(field, first); }

    std::size_t size_ = 0;
    std::vector<std::size_t> depth_starts_;
};
//! endregion

}  // namespace raystep::fast
