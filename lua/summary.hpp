// <out>/summary.json and its short printed form: what the deck declared,
// reported and how the run went, for people and for benchmark scripts.
#pragma once
#include <filesystem>
#include <iosfwd>

// The declaration only: the files that build or print JSON include json.hpp.
#include <nlohmann/json_fwd.hpp>

#include "deck.hpp"

namespace sphlua::lua {

// "ok", "running" (a run in progress, or killed: no process wrote its end),
// status_name() of the failure, or "internal_error".
std::string summary_status(const DeckRecord& record);

nlohmann::json summary_json(const DeckRecord& record);

// Writes summary_json(record) to `file` atomically (temporary file, then
// rename), so a reader never sees half a summary. Throws std::runtime_error.
void write_summary(const std::filesystem::path& file, const DeckRecord& record);

void print_summary(std::ostream& out, const DeckRecord& record);
// {"deck": ..., "parameters": {"name": {"type": "integer", "default": 10}, ...}}:
// a deck's declared parameters for tools (sphlua --list-params DECK).
nlohmann::json parameters_json(const DeckRecord& record);

}  // namespace sphlua::lua
