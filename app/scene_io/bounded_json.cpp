// app/scene_io/bounded_json.cpp — the SAX handler behind parse_bounded_json.
#include "app/scene_io/bounded_json.h"

#include <algorithm>
#include <optional>
#include <set>
#include <utility>

namespace app {
namespace {

using nlohmann::json;

/// What a value is, in words, for "the top level is an array, not an object".
const char* value_kind(json::value_t type) {
    switch (type) {
        case json::value_t::array:
            return "an array";
        case json::value_t::string:
            return "a string";
        case json::value_t::boolean:
            return "true or false";
        case json::value_t::null:
            return "null";
        default:
            return "a number";
    }
}

class BoundedSax : public nlohmann::json_sax<json> {
  public:
    BoundedSax(const std::function<bool(std::string_view)>& keep, const JsonBounds& bounds)
        : keep_(keep), bounds_(bounds) {}

    bool null() override { return scalar(json(nullptr)); }
    bool boolean(bool v) override { return scalar(json(v)); }
    bool number_integer(number_integer_t v) override { return scalar(json(v)); }
    bool number_unsigned(number_unsigned_t v) override { return scalar(json(v)); }
    bool number_float(number_float_t v, const string_t&) override { return scalar(json(v)); }
    bool string(string_t& v) override { return scalar(json(std::move(v))); }
    bool binary(binary_t&) override { return scalar(json(nullptr)); }  // not produced by JSON

    bool start_object(std::size_t) override { return open(json::object()); }
    bool start_array(std::size_t) override { return open(json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& name) override {
        if (skipping_ > 0) {
            return true;
        }
        if (kept_.empty()) {  // the top level
            if (!top_keys_.insert(name).second) {
                return refuse("duplicate key '" + shown(name) + "'");
            }
            if (top_keys_.size() > bounds_.max_top_level_keys) {
                return refuse("the top-level object has more than " +
                              std::to_string(bounds_.max_top_level_keys) + " keys");
            }
            skip_next_ = !keep_(name);
            if (skip_next_) {
                document_.skipped.push_back(name);
            }
            pending_key_ = std::move(name);
            return true;
        }
        Open& at = kept_.back();
        if (!at.keys.insert(name).second) {
            return refuse("duplicate key '" + shown(name) + "'");
        }
        pending_key_ = std::move(name);
        return true;
    }

    bool parse_error(std::size_t, const std::string&,
                     const nlohmann::detail::exception& e) override {
        // nlohmann's message carries the line and column: "[json.exception.parse_error.101] ..."
        const std::string what = e.what();
        const size_t bracket = what.find("] ");
        return refuse("not valid JSON: " +
                      what.substr(bracket == std::string::npos ? 0 : bracket + 2));
    }

    const std::optional<std::string>& error() const { return error_; }
    BoundedDocument take() { return std::move(document_); }

  private:
    struct Open {
        json* value;                 ///< the kept object or array being filled
        std::string name;            ///< its key (or "" in an array), for the path in messages
        std::set<std::string> keys;  ///< an object's keys so far
    };

    bool refuse(std::string message) {
        if (!error_) {
            error_ = std::move(message);
        }
        return false;  // stops the parse
    }

    /// The key path of `name` in the object being read: "scene.material.shininess".
    std::string shown(const std::string& name) const {
        std::string path;
        for (const Open& o : kept_) {
            if (!o.name.empty()) {
                path += o.name + ".";
            }
        }
        path += name;
        return path.size() > 60 ? path.substr(0, 57) + "..." : path;  // a key may be megabytes
    }

    /// Where the next value goes: nullptr while it is skipped (or it is the top level itself).
    json* slot() {
        if (kept_.empty()) {
            return &document_.kept[pending_key_];
        }
        json& parent = *kept_.back().value;
        if (parent.is_array()) {
            parent.push_back(nullptr);
            return &parent.back();
        }
        return &parent[pending_key_];
    }

    bool count_kept() {
        if (++kept_values_ > bounds_.max_kept_values) {
            return refuse("the scene holds more than " + std::to_string(bounds_.max_kept_values) +
                          " values (a scene has about 60)");
        }
        return true;
    }

    bool scalar(json value) {
        if (depth_ == 0) {
            return refuse(std::string("the top level is ") + value_kind(value.type()) +
                          ", not an object (a scene file is one JSON object)");
        }
        if (skipping_ > 0 || (kept_.empty() && skip_next_)) {
            skip_next_ = false;
            return true;
        }
        if (!count_kept()) {
            return false;
        }
        *slot() = std::move(value);
        return true;
    }

    bool open(json empty) {
        if (++depth_ > bounds_.max_depth) {
            return refuse("the JSON is nested deeper than " + std::to_string(bounds_.max_depth) +
                          " levels");
        }
        if (depth_ == 1) {
            return empty.is_object() ? true
                                     : refuse(
                                           "the top level is an array, not an object (a "
                                           "scene file is one JSON object)");
        }
        if (skipping_ > 0 || (kept_.empty() && skip_next_)) {
            skip_next_ = false;
            ++skipping_;
            return true;
        }
        if (!count_kept()) {
            return false;
        }
        const bool in_array = !kept_.empty() && kept_.back().value->is_array();
        json* at = slot();
        *at = std::move(empty);
        kept_.push_back({at, in_array ? std::string() : pending_key_, {}});
        return true;
    }

    bool close() {
        --depth_;
        if (skipping_ > 0) {
            --skipping_;
        } else if (!kept_.empty()) {
            kept_.pop_back();
        }
        return true;
    }

    const std::function<bool(std::string_view)>& keep_;
    const JsonBounds& bounds_;
    BoundedDocument document_;
    std::set<std::string> top_keys_;
    std::vector<Open> kept_;  // the kept containers open below the top level
    std::string pending_key_;
    bool skip_next_ = false;  // the top-level value about to start is not kept
    int skipping_ = 0;        // depth inside a skipped container
    int depth_ = 0;
    size_t kept_values_ = 0;
    std::optional<std::string> error_;
};

/// "line 3, column 7" of the byte at `offset`, counted from 1 as nlohmann's messages are.
std::string line_and_column(std::string_view text, size_t offset) {
    const std::string_view before = text.substr(0, offset);
    const auto line = static_cast<size_t>(std::ranges::count(before, '\n')) + 1;
    const size_t newline = before.rfind('\n');
    const size_t column = newline == std::string_view::npos ? offset + 1 : offset - newline;
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

engine::Result<BoundedDocument> parse_bounded_json(
    std::string_view text, const std::function<bool(std::string_view)>& keep,
    const JsonBounds& bounds) {
    // nlohmann's lexer takes a NUL for the end of input, so the bytes after one would go unread
    // where the same bytes after a space are refused: JSON text holds no NUL, so it is refused.
    if (const size_t nul = text.find('\0'); nul != std::string_view::npos) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            "not valid JSON: a NUL byte at " + line_and_column(text, nul) +
                                " (JSON is text and holds none)");
    }
    BoundedSax sax(keep, bounds);
    const bool ok = json::sax_parse(text, &sax);
    if (!ok || sax.error()) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            sax.error().value_or("not valid JSON"));
    }
    return sax.take();
}

}  // namespace app
