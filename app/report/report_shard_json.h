// app/report/report_shard_json.h — a report shard record (app/report/report_shard.h) as JSON and
// back: every field of every case, so the merged report's numbers are the shards' exactly
// (doubles are written in full; infinities and NaN as "inf", "-inf", "nan").
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "app/report/report_shard.h"

namespace app {

nlohmann::json report_shard_json(const ReportShard& shard);

/// The record `doc` holds; nullopt when a field is missing or has the wrong type. The maps come
/// back with their names (mode, rings, shininess) only: their data stays in the shard's files.
std::optional<ReportShard> report_shard_from_json(const nlohmann::json& doc);

}  // namespace app
