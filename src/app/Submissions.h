#pragma once
// What a class hands in, as `lightlab check` takes it: screenshots named one by one, or a folder
// of them, or a folder of students' folders (each its student's screenshots, and perhaps the scene
// file that student was given). Each screenshot with the student it belongs to.
#include <string>
#include <vector>

namespace lightlab::app {

struct Submission {
    std::string file;       // the screenshot (as the user named it, or inside a folder named)
    std::string student;    // the students' folder's name; a screenshot of its own: its name without the extension
    std::string sceneFile;  // its students' folder's scene file (one .toml there), or empty: the command's scene
};

// Every path in turn: a folder gives its pictures (.png, .jpg, .jpeg, any case), sorted by name,
// and those of its folders one level down (a student's folder each, with its scene file if it
// holds exactly one .toml); anything else is a screenshot itself (read, or said to be unreadable,
// later). A folder that holds no screenshot is refused (UsageError) where it is the only path,
// and is a screenshot that cannot be read among others; so is a student's folder with two scene
// files refused.
std::vector<Submission> submissions(const std::vector<std::string>& paths);

}  // namespace lightlab::app
