#pragma once
// The rules of when an option changes nothing: for each command and state, the options given that
// make no difference to what it makes (an egg's size on the cube, a lighting option to export, a
// format without colour), each said as a note. What a stage sets and what a mesh holds come from
// the tables (core::stageParameters(), Parameter::mesh).
#include "app/Options.h"
#include "core/SceneState.h"

#include <functional>
#include <string>
#include <vector>

namespace lightlab::app {

// Whether an option was given, by its long name ("--pattern"); for --compare, its parameter alone.
using IsGiven = std::function<bool(const std::string&)>;

// Notes for options that change nothing in what this command makes (the window is left out: its
// keys can switch to a stage or object where they act): "--egg-d4 changes nothing here: ...".
std::vector<std::string> unusedOptions(Command command, const IsGiven& given, const core::SceneState& s);

// What a mesh format drops (an STL's colours), and an STL's size in the millimetres a slicer
// reads it in unless --real-size made it so: notes added to the command line's.
void exportNotes(CommandLine& c, bool realSize, const IsGiven& given);

}  // namespace lightlab::app
