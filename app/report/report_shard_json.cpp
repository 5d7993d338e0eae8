// app/report/report_shard_json.cpp — a report shard record as JSON and back
// (app/report/report_shard_json.h).
#include "app/report/report_shard_json.h"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "engine/scene/enum_names.h"

namespace app {
namespace {

using nlohmann::json;

/// A double as JSON, infinities and NaN as text ("inf"), so every value reads back as it was.
json number(double v) {
    if (std::isfinite(v)) {
        return v;
    }
    return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

/// A number written by number(), or nullopt.
std::optional<double> number_from(const json& v) {
    if (v.is_number()) {
        return v.get<double>();
    }
    const std::string text = v.is_string() ? v.get<std::string>() : "";
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (text == "inf" || text == "-inf" || text == "nan") {
        return text == "nan" ? std::numeric_limits<double>::quiet_NaN()
                             : (text == "inf" ? kInf : -kInf);
    }
    return std::nullopt;
}

/// Reads the fields of one JSON object; a missing or mistyped field clears the shared `ok`.
class Fields {
  public:
    Fields(const json& j, std::shared_ptr<bool> ok) : j_(j), ok_(std::move(ok)) {
        *ok_ = *ok_ && j_.is_object();
    }
    double number(const char* key) const {
        const std::optional<double> v = number_from(at(key));
        *ok_ = *ok_ && v.has_value();
        return v.value_or(0.0);
    }
    int64_t integer(const char* key) const {
        const json& v = at(key);
        *ok_ = *ok_ && v.is_number_integer();
        return v.is_number_integer() ? v.get<int64_t>() : 0;
    }
    int small(const char* key) const {
        const int64_t v = integer(key);
        *ok_ = *ok_ && v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max();
        return static_cast<int>(v);
    }
    std::string text(const char* key) const {
        const json& v = at(key);
        *ok_ = *ok_ && v.is_string();
        return v.is_string() ? v.get<std::string>() : "";
    }
    bool flag(const char* key) const {
        const json& v = at(key);
        *ok_ = *ok_ && v.is_boolean();
        return v.is_boolean() && v.get<bool>();
    }
    Fields object(const char* key) const { return Fields(at(key), ok_); }
    const json& array(const char* key) const {
        const json& v = at(key);
        *ok_ = *ok_ && v.is_array();
        return v.is_array() ? v : empty_array();
    }

  private:
    static const json& empty_array() {
        static const json kEmpty = json::array();
        return kEmpty;
    }
    const json& at(const char* key) const {
        static const json kNull;
        if (!j_.is_object() || !j_.contains(key)) {
            *ok_ = false;
            return kNull;
        }
        return j_[key];
    }
    const json& j_;
    std::shared_ptr<bool> ok_;
};

engine::Shading shading_named(const std::string& name, bool& ok) {
    const auto shading = engine::value_named<engine::Shading>(name);
    ok = ok && shading.has_value();
    return shading.value_or(engine::Shading::kPhong);
}

json case_json(const CaseResult& c) {
    const engine::ImageErrorStats& e = c.error;
    return {{"mode", engine::to_string(c.shading)},
            {"lighting", engine::to_string(c.lighting)},
            {"rings", c.rings},
            {"segments", c.segments},
            {"shininess", number(c.shininess)},
            {"triangles", c.triangles},
            {"error",
             {{"rmse", number(e.rmse)},
              {"mean_abs", number(e.mean_abs)},
              {"max_abs", number(e.max_abs)},
              {"p999", number(e.p999)},
              {"psnr_db", number(e.psnr_db)},
              {"frac_over_1lsb", number(e.frac_over_1lsb)},
              {"tolerance", number(e.tolerance)},
              {"over_tolerance", e.over_tolerance},
              {"frac_over_tolerance", number(e.frac_over_tolerance)},
              {"compared", e.compared},
              {"masked", e.masked},
              {"worst_x", e.worst_x},
              {"worst_y", e.worst_y}}},
            {"band_fraction", number(c.band_fraction)},
            {"non_finite", c.non_finite},
            {"gpu_ms", number(c.gpu_ms)},
            {"cpu_ms", number(c.cpu_ms)},
            {"frames", c.frames}};
}

CaseResult case_from(const Fields& f, bool& ok) {
    CaseResult c;
    c.shading = shading_named(f.text("mode"), ok);
    const auto lighting = engine::value_named<engine::LightingModel>(f.text("lighting"));
    ok = ok && lighting.has_value();
    c.lighting = lighting.value_or(engine::LightingModel::kPhong);
    c.rings = f.small("rings");
    c.segments = f.small("segments");
    c.shininess = f.number("shininess");
    c.triangles = static_cast<uint64_t>(f.integer("triangles"));
    const Fields e = f.object("error");
    c.error.rmse = e.number("rmse");
    c.error.mean_abs = e.number("mean_abs");
    c.error.max_abs = e.number("max_abs");
    c.error.p999 = e.number("p999");
    c.error.psnr_db = e.number("psnr_db");
    c.error.frac_over_1lsb = e.number("frac_over_1lsb");
    c.error.tolerance = e.number("tolerance");
    c.error.over_tolerance = static_cast<uint64_t>(e.integer("over_tolerance"));
    c.error.frac_over_tolerance = e.number("frac_over_tolerance");
    c.error.compared = static_cast<uint64_t>(e.integer("compared"));
    c.error.masked = static_cast<uint64_t>(e.integer("masked"));
    c.error.worst_x = e.small("worst_x");
    c.error.worst_y = e.small("worst_y");
    c.band_fraction = f.number("band_fraction");
    c.non_finite = static_cast<uint64_t>(f.integer("non_finite"));
    c.gpu_ms = f.number("gpu_ms");
    c.cpu_ms = f.number("cpu_ms");
    c.frames = f.small("frames");
    return c;
}

json extreme_json(const ExtremeResult& e) {
    return {{"name", e.name},
            {"what", e.what},
            {"tolerance", number(e.tolerance)},
            {"allowed_fraction", number(e.allowed_fraction)},
            {"against_baseline", e.against_baseline},
            {"max_error", number(e.max_error)},
            {"frac_over_tolerance", number(e.frac_over_tolerance)},
            {"non_finite", e.non_finite},
            {"masked_fraction", number(e.masked_fraction)},
            {"pass", e.pass}};
}

ExtremeResult extreme_from(const Fields& f) {
    ExtremeResult e;
    e.name = f.text("name");
    e.what = f.text("what");
    e.tolerance = f.number("tolerance");
    e.allowed_fraction = f.number("allowed_fraction");
    e.against_baseline = f.flag("against_baseline");
    e.max_error = f.number("max_error");
    e.frac_over_tolerance = f.number("frac_over_tolerance");
    e.non_finite = static_cast<uint64_t>(f.integer("non_finite"));
    e.masked_fraction = f.number("masked_fraction");
    e.pass = f.flag("pass");
    return e;
}

json config_json(const SweepConfig& c) {
    json shininess = json::array();
    for (double s : c.shininess) {
        shininess.push_back(number(s));
    }
    return {{"rings", c.rings},
            {"shininess", shininess},
            {"width", c.width},
            {"height", c.height},
            {"frames", c.frames}};
}

}  // namespace

json report_shard_json(const ReportShard& s) {
    const ReportData& d = s.data;
    json doc = {{"shard",
                 {{"index", s.shard.index},
                  {"count", s.shard.count},
                  {"first_case", s.cases.begin},
                  {"end_case", s.cases.end},
                  {"cases", s.cases_total},
                  {"first_extreme", s.extreme.begin},
                  {"end_extreme", s.extreme.end},
                  {"extreme_cases", s.extreme_total}}},
                {"config", config_json(d.sweep.config)},
                {"device",
                 {{"name", d.device.name},
                  {"driver_name", d.device.driver_name},
                  {"driver_info", d.device.driver_info},
                  {"api_version", d.device.api_version}}},
                {"command", d.command},
                {"sweep_wall_s", number(d.sweep.wall_s)},
                {"total_wall_s", number(d.total_wall_s)},
                {"cases", json::array()},
                {"maps", json::array()},
                {"extreme", json::array()}};
    for (const CaseResult& c : d.sweep.cases) {
        doc["cases"].push_back(case_json(c));
    }
    for (const ErrorMap& m : d.sweep.maps) {
        doc["maps"].push_back({{"mode", engine::to_string(m.shading)},
                               {"rings", m.rings},
                               {"shininess", number(m.shininess)}});
    }
    for (const ExtremeResult& e : d.extreme) {
        doc["extreme"].push_back(extreme_json(e));
    }
    return doc;
}

std::optional<ReportShard> report_shard_from_json(const json& doc) {
    auto ok = std::make_shared<bool>(true);
    const Fields f(doc, ok);
    ReportShard s;
    const Fields shard = f.object("shard");
    s.shard = Shard{shard.small("index"), shard.small("count")};
    s.cases = Block{shard.small("first_case"), shard.small("end_case")};
    s.cases_total = shard.small("cases");
    s.extreme = Block{shard.small("first_extreme"), shard.small("end_extreme")};
    s.extreme_total = shard.small("extreme_cases");
    ReportData& d = s.data;
    const Fields config = f.object("config");
    for (const json& r : config.array("rings")) {
        *ok = *ok && r.is_number_integer();
        d.sweep.config.rings.push_back(r.is_number_integer() ? r.get<int>() : 0);
    }
    for (const json& v : config.array("shininess")) {
        const auto value = number_from(v);
        *ok = *ok && value.has_value();
        d.sweep.config.shininess.push_back(value.value_or(0.0));
    }
    d.sweep.config.width = static_cast<uint32_t>(config.small("width"));
    d.sweep.config.height = static_cast<uint32_t>(config.small("height"));
    d.sweep.config.frames = config.small("frames");
    const Fields device = f.object("device");
    d.device.name = device.text("name");
    d.device.driver_name = device.text("driver_name");
    d.device.driver_info = device.text("driver_info");
    d.device.api_version = static_cast<uint32_t>(device.integer("api_version"));
    d.command = f.text("command");
    d.sweep.wall_s = f.number("sweep_wall_s");
    d.total_wall_s = f.number("total_wall_s");
    bool named = true;
    for (const json& c : f.array("cases")) {
        d.sweep.cases.push_back(case_from(Fields(c, ok), named));
    }
    for (const json& m : f.array("maps")) {
        const Fields map(m, ok);
        ErrorMap e;
        e.shading = shading_named(map.text("mode"), named);
        e.rings = map.small("rings");
        e.shininess = map.number("shininess");
        d.sweep.maps.push_back(std::move(e));
    }
    for (const json& e : f.array("extreme")) {
        d.extreme.push_back(extreme_from(Fields(e, ok)));
    }
    if (!*ok || !named || s.shard.count < 1 || s.shard.index < 0 ||
        s.shard.index >= s.shard.count) {
        return std::nullopt;
    }
    return s;
}

}  // namespace app
