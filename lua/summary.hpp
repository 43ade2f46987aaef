// <out>/summary.json and its short printed form: what the deck declared,
// reported and how the run went, for people and for benchmark scripts.
#pragma once
#include <filesystem>
#include <iosfwd>

#include <nlohmann/json.hpp>

#include "deck.hpp"

namespace sphlua::lua {

nlohmann::json summary_json(const DeckRecord& record);

// Writes summary_json(record) to `file` atomically (temporary file, then
// rename), so a reader never sees half a summary. Throws std::runtime_error.
void write_summary(const std::filesystem::path& file, const DeckRecord& record);

void print_summary(std::ostream& out, const DeckRecord& record);

}  // namespace sphlua::lua
