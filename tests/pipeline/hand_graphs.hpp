// Graphs built by hand (no builder) for tests of the SystemC side and the estimate.
#pragma once

#include "graph/graph.hpp"

namespace testsupport {

using namespace hls4pc;

// The section-8 timing these hand derivations assume (the ideal schedule).
inline graph::LatencyParams ideal_latency(int ii, int depth) {
    graph::LatencyParams l;
    l.ii = ii;
    l.depth = depth;
    l.schedule = graph::ScheduleSource::Ideal;
    return l;
}

// source -> A (relu, 3 lanes, depth 2) -> B (dwc 3 -> 1 lanes, depth 1) -> sink, 4 pixels
// a frame (the cycle-by-cycle derivation is in token_timing_test.cpp).
inline graph::Graph two_stage_graph() {
    graph::Graph g;
    g.model_name = "two-stage";
    g.points = 4;
    g.clock_mhz = 100;
    const fx::Format f = fx::Format::parse("ap_fixed<8,3>");
    g.point_format = f;
    kernels::ReluConfig relu;
    relu.channels = 3;
    relu.simd = 3;
    relu.input = relu.output = f;
    kernels::DwcConfig dwc;
    dwc.channels = 3;
    dwc.in_lanes = 3;
    dwc.out_lanes = 1;
    dwc.format = f;
    graph::StageNode a, b;
    a.name = "A";
    a.config = relu;
    a.latency = ideal_latency(1, 2);
    b.name = "B";
    b.config = dwc;
    b.latency = ideal_latency(1, 1);
    for (auto* n : {&a, &b}) {
        n->pixels_in = n->pixels_out = 4;
        n->inputs = {0};
        n->outputs = {0};
    }
    a.inputs = {0};
    a.outputs = {1};
    b.inputs = {1};
    b.outputs = {2};
    g.stages = {a, b};
    auto channel = [&](const char* name, int from, int to, int lanes) {
        graph::Channel c;
        c.name = name;
        c.producer = from;
        c.consumer = to;
        c.lanes = lanes;
        c.format = f;
        c.values_per_token = 3;
        c.words_per_token = 3 / lanes;
        c.tokens_per_frame = 4;
        return c;
    };
    g.channels = {channel("input->A", -1, 0, 3), channel("A->B", 0, 1, 3), channel("B->output", 1, -1, 1)};
    g.input_channel = 0;
    g.output_channel = 2;
    g.score_channel = 1;
    return g;
}


// source -> add(a) -> split -> sink, split:1 -> relu -> add(b): a cycle, so it deadlocks.
inline graph::Graph miswired_graph() {
    graph::Graph g;
    g.points = 4;
    const fx::Format f = fx::Format::parse("ap_fixed<8,3>");
    g.point_format = f;
    auto node = [&](const char* name, graph::StageConfig cfg, std::vector<int> in, std::vector<int> out) {
        graph::StageNode n;
        n.name = name;
        n.config = std::move(cfg);
        n.pixels_in = n.pixels_out = 4;
        n.inputs = std::move(in);
        n.outputs = std::move(out);
        n.latency = ideal_latency(1, 1);
        return n;
    };
    kernels::AddConfig add;
    add.channels = add.simd = 3;
    add.input_a = add.input_b = add.output = f;
    kernels::ReluConfig relu;
    relu.channels = relu.simd = 3;
    relu.input = relu.output = f;
    g.stages = {node("add", add, {0, 4}, {1}), node("split", graph::SplitConfig{3, 3, f}, {1}, {2, 3}),
                node("relu", relu, {3}, {4})};
    auto ch = [&](const char* name, int from, int port, int to) {
        graph::Channel c;
        c.name = name;
        c.producer = from;
        c.producer_port = port;
        c.consumer = to;
        c.lanes = 3;
        c.format = f;
        c.values_per_token = 3;
        c.tokens_per_frame = 4;
        return c;
    };
    g.channels = {ch("input->add", -1, 0, 0), ch("add->split", 0, 0, 1), ch("split:0->output", 1, 0, -1),
                  ch("split:1->relu", 1, 1, 2), ch("relu->add:1", 2, 0, 0)};
    g.channels[4].consumer_port = 1;
    g.input_channel = 0;
    g.output_channel = 2;
    g.score_channel = 1;
    return g;
}


}  // namespace testsupport
