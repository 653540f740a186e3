#include "cost_history.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace viewer {

namespace {

const ImU32 kPassColours[] = {IM_COL32(90, 170, 255, 255), IM_COL32(255, 150, 60, 255), IM_COL32(120, 220, 120, 255),
                              IM_COL32(230, 100, 200, 255), IM_COL32(240, 220, 90, 255), IM_COL32(100, 220, 220, 255)};

std::string csv_quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace

void CostHistory::push(const FrameRecord& r) {
    samples_.push_back({r.frame_ms, r.cost.pass_ms});
    while (samples_.size() > kFrames) samples_.pop_front();
    latest_ = r;
}

void CostHistory::draw() const {
    // Pass names of the visible window, each with its own colour, stacked bottom up.
    std::vector<std::string> names;
    std::vector<double> heights;
    for (const Sample& s : samples_) {
        double stacked = 0.0;
        for (const TechniqueCost::Pass& p : s.passes) {
            if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
            stacked += p.gpu_ms;
        }
        heights.push_back(std::max(s.frame_ms, stacked));
    }
    // The scale follows the 95th percentile, so one slow frame (a shader compile, a
    // re-created shadow map) does not flatten the rest; taller samples are clipped.
    double top = 1.0;
    if (!heights.empty()) {
        std::sort(heights.begin(), heights.end());
        top = std::max(top, heights[std::min(heights.size() - 1, heights.size() * 95 / 100)] * 1.2);
    }
    const float width = ImGui::GetContentRegionAvail().x;
    const float height = ImGui::GetFontSize() * 7.0f;
    const ImVec2 a = ImGui::GetCursorScreenPos();
    const ImVec2 b(a.x + width, a.y + height);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(a, b, IM_COL32(20, 22, 28, 255));
    const double n = double(CostHistory::kFrames);
    auto x_of = [&](size_t i) { return a.x + float(double(i + (kFrames - samples_.size())) / (n - 1.0)) * width; };
    auto y_of = [&](double ms) { return b.y - float(std::min(ms, top) / top) * height; };
    for (size_t i = 0; i < samples_.size(); ++i) {
        double base = 0.0;
        for (size_t k = 0; k < names.size(); ++k) {
            double ms = 0.0;
            for (const TechniqueCost::Pass& p : samples_[i].passes)
                if (p.name == names[k]) ms = p.gpu_ms;
            if (ms <= 0.0) continue;
            const float x = x_of(i);
            draw->AddLine(ImVec2(x, y_of(base)), ImVec2(x, y_of(base + ms)), kPassColours[k % 6], std::max(1.0f, width / float(n)));
            base += ms;
        }
    }
    for (size_t i = 1; i < samples_.size(); ++i)
        draw->AddLine(ImVec2(x_of(i - 1), y_of(samples_[i - 1].frame_ms)), ImVec2(x_of(i), y_of(samples_[i].frame_ms)),
                      IM_COL32(255, 255, 255, 220), 1.5f);
    char label[64];
    std::snprintf(label, sizeof label, "%.1f ms", top);
    draw->AddText(ImVec2(a.x + 3, a.y + 1), IM_COL32(200, 200, 200, 200), label);
    ImGui::Dummy(ImVec2(width, height));
    ImGui::TextColored(ImVec4(1, 1, 1, 1), "frame %.2f ms", latest_.frame_ms);
    ImGui::SameLine();
    ImGui::Text("| %s GPU %.3f ms", latest_.technique.c_str(), latest_.cost.gpu_ms);
    for (size_t k = 0; k < names.size(); ++k) {
        double ms = 0.0;
        for (const TechniqueCost::Pass& p : latest_.cost.pass_ms)
            if (p.name == names[k]) ms = p.gpu_ms;
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kPassColours[k % 6]), "  %s %.3f ms", names[k].c_str(), ms);
    }
    ImGui::Text("passes %u, draws %u, calls %d", latest_.cost.passes, latest_.cost.draws, latest_.cost.calls);
    ImGui::Text("fragments %.3g, GPU memory %.2f MiB", double(latest_.cost.samples),
                double(latest_.cost.gpu_memory) / 1048576.0);
}

Recorder::~Recorder() {
    if (file_) std::fclose(file_);
}

void Recorder::open(const std::string& path) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) throw std::runtime_error("cannot write --record file '" + path + "'");
    std::fprintf(file_, "frame,time_s,technique,settings,lights,compare,frame_ms,gpu_ms,pass_gpu_ms,passes,draw_calls,"
                        "samples_passed,gpu_memory_bytes\n");
    std::fflush(file_);
}

void Recorder::write(const FrameRecord& r) {
    if (!file_) return;
    std::string passes;
    for (const TechniqueCost::Pass& p : r.cost.pass_ms) {
        char ms[48];
        std::snprintf(ms, sizeof ms, "%.4f", p.gpu_ms);
        passes += (passes.empty() ? "" : ";") + p.name + "=" + ms;
    }
    std::fprintf(file_, "%ld,%.4f,%s,%s,%s,%s,%.4f,%.4f,%s,%u,%u,%llu,%llu\n", r.frame, r.time_s, r.technique.c_str(),
                 csv_quote(r.settings).c_str(), csv_quote(r.lights).c_str(), r.compare.c_str(), r.frame_ms, r.cost.gpu_ms,
                 csv_quote(passes).c_str(), r.cost.passes, r.cost.draws, static_cast<unsigned long long>(r.cost.samples),
                 static_cast<unsigned long long>(r.cost.gpu_memory));
    std::fflush(file_);
}

}  // namespace viewer
