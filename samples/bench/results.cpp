#include "results.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace bench {

namespace {

nlohmann::json optional_number(const std::optional<double>& v) {
    return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

void ensure_parent(const std::string& path) {
    const std::filesystem::path p(path);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

}  // namespace

void write_json(const std::string& path, const std::vector<Record>& records, const RunInfo& run) {
    nlohmann::json out;
    out["renderer"] = run.renderer;
    out["device"] = run.device;
    out["timing"] = run.timing;
    out["mode"] = run.mode;
    out["warmup"] = run.warmup;
    out["frames"] = run.frames;
    out["records"] = nlohmann::json::array();
    for (const Record& r : records) {
        nlohmann::json j;
        j["scene"] = r.scene;
        j["view"] = r.view;
        j["light"] = r.light;
        j["technique"] = r.technique;
        j["label"] = r.label;
        j["is_default"] = r.is_default;
        nlohmann::json params = nlohmann::json::object(), params_text = nlohmann::json::object();
        for (const ParamValue& p : r.params) {
            params[p.name] = p.value;
            params_text[p.name] = p.text;
        }
        j["params"] = params;
        j["params_text"] = params_text;
        j["frame_ms"] = {{"median", r.frame_median}, {"min", r.frame_min}, {"max", r.frame_max}};
        j["wall_ms_median"] = r.wall_median;
        j["gpu_ms_median"] = r.gpu_median;
        j["cpu_ms_median"] = r.cpu_median;
        nlohmann::json gpu = nlohmann::json::object();
        for (const auto& [name, ms] : r.gpu_ms) gpu[name] = ms;
        j["gpu_ms"] = gpu;
        nlohmann::json samples = nlohmann::json::object();
        for (const auto& [name, n] : r.samples_by_pass) samples[name] = n;
        j["samples_by_pass"] = samples;
        j["ratio_to_none"] = r.ratio_to_none;
        j["error"] = {{"misclassified", optional_number(r.error.misclassified)},
                      {"silhouette_pixels", r.error.silhouette_pixels ? nlohmann::json(*r.error.silhouette_pixels)
                                                                      : nlohmann::json(nullptr)},
                      {"mae", optional_number(r.error.mae)},
                      {"rmse", optional_number(r.error.rmse)},
                      {"max", optional_number(r.error.max)},
                      {"halo_mae", optional_number(r.error.halo_mae)},
                      {"halo_pixels", r.error.halo_pixels ? nlohmann::json(*r.error.halo_pixels) : nlohmann::json(nullptr)},
                      {"reference_shadowed", r.error.misclassified ? nlohmann::json(r.error.reference_shadowed)
                                                                   : nlohmann::json(nullptr)}};
        j["samples_passed"] = r.samples_passed;
        j["passes"] = r.passes;
        j["draw_calls"] = r.draw_calls;
        j["gpu_memory_bytes"] = r.gpu_memory_bytes;
        j["renderer"] = r.renderer;
        j["triangles"] = r.triangles;
        j["resolution"] = std::to_string(r.width) + "x" + std::to_string(r.height);
        j["image"] = r.image;
        j["error_image"] = r.error_image;
        for (const auto& [key, text] : r.extra_text) j[key] = text;
        for (const auto& [key, number] : r.extra_numbers) j[key] = number;
        out["records"].push_back(j);
    }
    ensure_parent(path);
    std::ofstream f(path);
    if (!f) throw std::runtime_error("cannot write '" + path + "'");
    f << out.dump(2) << "\n";
}

void write_csv(const std::string& path, const std::vector<Record>& records) {
    ensure_parent(path);
    std::ofstream f(path);
    if (!f) throw std::runtime_error("cannot write '" + path + "'");
    f << "scene,view,light,technique,settings,frame_ms_median,frame_ms_min,frame_ms_max,ratio_to_none,"
         "misclassified,silhouette_pixels,mae,rmse,max,samples_passed,passes,draw_calls,gpu_memory_bytes,renderer,wall_ms_median,gpu_ms_median\n";
    auto opt = [](const std::optional<double>& v) { return v ? fmt("%.6g", *v) : std::string(); };
    for (const Record& r : records) {
        f << csv_field(r.scene) << ',' << csv_field(r.view) << ',' << r.light << ',' << r.technique << ','
          << csv_field(r.label) << ',' << fmt("%.4f", r.frame_median) << ',' << fmt("%.4f", r.frame_min) << ','
          << fmt("%.4f", r.frame_max) << ',' << fmt("%.4f", r.ratio_to_none) << ',' << opt(r.error.misclassified)
          << ',' << (r.error.silhouette_pixels ? std::to_string(*r.error.silhouette_pixels) : "") << ','
          << opt(r.error.mae) << ',' << opt(r.error.rmse) << ',' << opt(r.error.max) << ',' << r.samples_passed << ','
          << r.passes << ',' << r.draw_calls << ',' << r.gpu_memory_bytes << ',' << csv_field(r.renderer) << ',' << fmt("%.4f", r.wall_median) << ','
          << fmt("%.4f", r.gpu_median) << '\n';
    }
}

void print_table(const std::vector<Record>& records) {
    std::printf("%-10s %-6s %-11s %-10s %-34s %9s %7s %9s %8s %12s %9s\n", "scene", "view", "light", "technique",
                "settings", "frame ms", "x none", "misclass", "MAE", "fragments", "memory");
    for (const Record& r : records) {
        const std::string mis = r.error.misclassified ? fmt("%.3f%%", 100.0 * *r.error.misclassified) : "-";
        const std::string mae = r.error.mae ? fmt("%.4f", *r.error.mae) : "-";
        const std::string mem = fmt("%.1f MB", double(r.gpu_memory_bytes) / (1024.0 * 1024.0));
        std::printf("%-10.10s %-6.6s %-11.11s %-10.10s %-34.34s %9.2f %7.2f %9s %8s %12llu %9s\n", r.scene.c_str(),
                    r.view.c_str(), r.light.c_str(), r.technique.c_str(), r.label.c_str(), r.frame_median,
                    r.ratio_to_none, mis.c_str(), mae.c_str(), static_cast<unsigned long long>(r.samples_passed),
                    mem.c_str());
    }
}

}  // namespace bench
