// EmbreeGlassRenderer's breadth-first mode (embree_glass.hpp): a block of rows traced depth by
// depth, each depth's rays handed to rtcIntersect16 in full packets, and the colours put
// together from the deepest depth up as chapter 09's recursion adds them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "chapters/10_fast/bench/embree_glass.hpp"

namespace raystep::bench {

// The rays and nodes of a block of rows in EmbreeGlassRenderer::trace_block16.
struct GlassBlock {
    struct Waiting {  // a ray to trace at the current depth
        Ray ray;
        float weight;
        float share;  // of its parent's colour
        int parent;   // its parent's node; -1 for a primary ray
        int media;    // its Media in `media`: a reflected ray's is its parent's
    };
    struct Node {  // a traced ray, waiting for its children's colours
        vec3 colour;
        vec3 dim;  // beer_lambert on the way to the hit, applied once the children are in
        bool absorbs;
        float share;
        int parent;
    };
    std::vector<Waiting> now, next;
    std::vector<Media> media;
    std::vector<Node> nodes;               // depth by depth
    std::vector<std::size_t> depth_start;  // where each depth's nodes begin
    std::vector<int> found;                // a shadow ray's objects (through_to_light)

    void clear()
    {
        now.clear();
        next.clear();
        media.assign(1, Media{});  // air, the primary rays'
        nodes.clear();
        depth_start.clear();
    }
};

// Breadth first over rows first_row to end_row - 1 (a block of parallel_blocks', which bounds
// the memory): the primary rays, then all their reflected and transmitted rays, and so on,
// each depth's rays handed to rtcIntersect16 sixteen at a time (only the last packet of a
// depth partial), however few of a row's pixels the glass rays came from. Every traced ray
// leaves a node: its own light, the absorption on its way, and a link to its parent with its
// share; the primary rays' nodes are the pixels, in order. The colours are put together
// afterwards from the deepest depth up, children in the order they were sent (reflected, then
// transmitted), which is the order and the arithmetic of chapter 09's recursion: own +
// reflected_share * child + transmitted_share * child, then the medium's absorption. Shadow
// rays stay rtcOccluded1, one per light as each surface is shaded: each needs its own list of
// objects from the filter, and packing them would only move that bookkeeping into sixteen
// lists a packet.
inline void EmbreeGlassRenderer::trace_block16(int first_row, int end_row, Image& image,
                                               Counters& c) const
{
    // Kept by each of the kept render threads (workers_for): a block's rays reuse the memory of
    // the block before, where a fresh megabyte per block costs page faults.
    thread_local GlassBlock b;
    b.clear();
    const int width = camera_.width;
    for (int y = first_row; y < end_row; ++y)
        for (int x = 0; x < width; ++x)
            b.now.push_back({{camera_.eye, table_.at(x, y)}, 1.0f, 1.0f, -1, 0});
    c.primary_rays += b.now.size();

    for (int depth = 0; !b.now.empty(); ++depth) {
        b.depth_start.push_back(b.nodes.size());
        for (std::size_t first = 0; first < b.now.size(); first += 16) {
            const int lanes = static_cast<int>(std::min<std::size_t>(16, b.now.size() - first));
            alignas(64) RTCRayHit16 rh;
            alignas(64) int valid[16];
            for (int l = 0; l < 16; ++l) {
                valid[l] = l < lanes ? -1 : 0;
                if (l < lanes)
                    set_lane(rh.ray, l, b.now[first + static_cast<std::size_t>(l)].ray, INFINITY);
                else
                    set_idle_lane(rh.ray, l);
                rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
            }
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            if (depth == 0) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            rtcIntersect16(valid, embree_.get(), &context, &rh);
            for (int l = 0; l < lanes; ++l) {
                const GlassBlock::Waiting w = b.now[first + static_cast<std::size_t>(l)];
                ++c.per_depth[static_cast<std::size_t>(depth)];
                GlassBlock::Node node{scene_.background, vec3(1.0f), false, w.share, w.parent};
                if (rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID) {
                    ++c.hits;
                    const Hit hit{rh.ray.tfar[l],
                                  embree_.object(rh.hit.geomID[l], rh.hit.primID[l])};
                    const Media& media = b.media[static_cast<std::size_t>(w.media)];
                    const Shaded s = shade(w.ray, hit, media, depth, w.weight, c, b.found);
                    node.colour = s.own;
                    node.absorbs = media.absorption() != vec3(0.0f);
                    if (node.absorbs)
                        node.dim =
                            beer_lambert(media.absorption(), hit.t * glm::length(w.ray.direction));
                    const int parent = static_cast<int>(b.nodes.size());
                    for (int i = 0; i < s.count; ++i) {
                        int m = w.media;
                        // after the last read of `media`: the push may move it
                        if (s.next[i].crosses) {
                            m = static_cast<int>(b.media.size());
                            b.media.push_back(s.beyond);
                        }
                        b.next.push_back(
                            {s.next[i].ray, s.next[i].weight, s.next[i].share, parent, m});
                    }
                }
                b.nodes.push_back(node);
            }
        }
        b.now.swap(b.next);
        b.next.clear();
    }
    b.depth_start.push_back(b.nodes.size());

    auto finished = [](const GlassBlock::Node& n) {
        return n.absorbs ? n.colour * n.dim : n.colour;
    };
    for (std::size_t d = b.depth_start.size() - 2; d >= 1; --d)
        for (std::size_t i = b.depth_start[d]; i < b.depth_start[d + 1]; ++i)
            b.nodes[static_cast<std::size_t>(b.nodes[i].parent)].colour +=
                b.nodes[i].share * finished(b.nodes[i]);
    for (int y = first_row; y < end_row; ++y)
        for (int x = 0; x < width; ++x)
            srgb_.set_pixel(
                image, x, y,
                finished(b.nodes[static_cast<std::size_t>((y - first_row) * width + x)]));
}

}  // namespace raystep::bench
