// Parameters as a plugin's code sees them: declared once in a table (param_* below) and
// read back by id through one typed accessor, so no plugin keeps indices or counts by hand.
//
//     constexpr plugin::Param<int> kResolution{1};
//     constexpr plugin::Param<Filter> kFilter{7};           // an ENUM read as its C++ enum
//     ... param_int(kResolution, "resolution", ...), param_enum(kFilter, "filter", ..., kLabels)
//     const int resolution = plugin::param(call, kResolution);
#pragma once

#include <antumbra/plugin.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace antumbra::plugin {

// A parameter id together with the C++ type its value is read as (bool, an integer type,
// an enum, or a floating-point type). Converts to the bare id where a table needs one.
template <class T>
struct Param {
    uint32_t id;
    constexpr operator uint32_t() const { return id; }
};

// The current value of parameter `id` in a call. Throws std::out_of_range (which the
// plugin base turns into ANTUMBRA_ERROR_PLUGIN with the message) when the call has no
// parameter of that id: a plugin reading a parameter it never declared.
double param_value(const antumbra_call& call, uint32_t id);

template <class T>
T param(const antumbra_call& call, Param<T> key) {
    const double v = param_value(call, key.id);
    if constexpr (std::is_same_v<T, bool>) {
        return v != 0.0;
    } else if constexpr (std::is_enum_v<T>) {
        return static_cast<T>(static_cast<std::underlying_type_t<T>>(v));
    } else {
        static_assert(std::is_arithmetic_v<T>, "a parameter reads as bool, an integer, an enum or a float");
        return static_cast<T>(v);
    }
}

// Arrays passed with their length, so tables carry no hand-kept counts.
struct Sweep {
    const double* values = nullptr;
    uint32_t count = 0;
    constexpr Sweep() = default;
    template <size_t N>
    constexpr Sweep(const double (&v)[N]) : values(v), count(uint32_t(N)) {}
};

struct Labels {
    const char* const* labels = nullptr;
    uint32_t count = 0;
    template <size_t N>
    constexpr Labels(const char* const (&l)[N]) : labels(l), count(uint32_t(N)) {}
};

struct ParamList {
    const antumbra_param_info* params = nullptr;
    uint32_t count = 0;
    constexpr ParamList() = default;
    template <size_t N>
    constexpr ParamList(const antumbra_param_info (&p)[N]) : params(p), count(uint32_t(N)) {}
    // The vector must outlive the plugin's table (a function-local static does).
    ParamList(const std::vector<antumbra_param_info>& v) : params(v.data()), count(uint32_t(v.size())) {}
};

// Parameter descriptions, so a plugin's table reads as a list.
antumbra_param_info param_bool(uint32_t id, const char* name, const char* description, bool default_value,
                               uint32_t flags = 0);
antumbra_param_info param_int(uint32_t id, const char* name, const char* description, int min_value,
                              int max_value, int default_value, uint32_t flags = 0, Sweep sweep = {});
antumbra_param_info param_float(uint32_t id, const char* name, const char* description, double min_value,
                                double max_value, double default_value, uint32_t flags = 0, Sweep sweep = {});
antumbra_param_info param_enum(uint32_t id, const char* name, const char* description, Labels labels,
                               uint32_t default_value, uint32_t flags = 0, Sweep sweep = {});

}  // namespace antumbra::plugin
