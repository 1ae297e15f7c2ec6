#pragma once
// A state as a web address's query: every parameter a query parameter named as its long option
// (`?stage=spot&rotate-x=30&eye=6,4,5`), a flag as NAME=1 or NAME=0 (`two-sided=1`), the lights
// as `light=type:spot;position:0,4,0;...` (repeatable, the scene file's keys, core::parseLightSpec).
// Read through the command line's own parser, so that a bad value gives the message the command
// line gives; one bad parameter leaves the others standing. The web page's address, and tested
// natively.
#include "core/SceneState.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lightlab::app {

// One NAME=VALUE of a query, percent-decoded ('+' is a space).
struct QueryItem {
    std::string name, value;
};
std::vector<QueryItem> parseQuery(std::string_view query);  // "a=1&b=2", with or without the '?'

// The command-line arguments of one item: {"--light", SPEC}, {"--two-sided=true"}, {"--ambient", "0.7"}.
std::vector<std::string> queryArguments(const QueryItem& item);

struct LoadedQuery {
    core::SceneState state;
    std::vector<QueryItem> accepted;                    // the items the state is made of
    std::vector<std::pair<std::string, std::string>> errors;  // a refused item's name, the command line's message
};
// The state of a query: each item in turn, kept where the command line takes it with the items
// kept before it (a spot axis after its position), and the refused ones tried once more at the end.
LoadedQuery loadQuery(std::string_view query);

// The query of a state: the stage, then each parameter that differs from the stage's own, the
// lights where they differ from the stage's, and the picture's size; loadQuery reads it back to
// the same state.
std::string writeQuery(const core::SceneState& state);

// Percent-encoding for a query's value: letters, digits and - _ . , : ; ~ / stay as they are.
std::string percentEncoded(std::string_view text);

}  // namespace lightlab::app
