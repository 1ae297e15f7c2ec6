#include "app/ClassReport.h"

#include "app/CheckReport.h"
#include "core/CheckHidden.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/Png.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace lightlab::app {

namespace {

std::string base64(const std::vector<std::uint8_t>& bytes) {
    static constexpr char DIGITS[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t n = std::uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0u) |
                                (i + 2 < bytes.size() ? std::uint32_t(bytes[i + 2]) : 0u);
        out += DIGITS[n >> 18 & 63];
        out += DIGITS[n >> 12 & 63];
        out += i + 1 < bytes.size() ? DIGITS[n >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? DIGITS[n & 63] : '=';
    }
    return out;
}

std::string html(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string mistakeOf(const ClassRow& r) {
    return r.result && r.result->verdict == core::Verdict::Mistake ? std::string(core::mistakeName(r.result->mistake)) : "";
}

std::string joined(const std::vector<core::Mistake>& ms) {
    std::string out;
    for (core::Mistake m : ms) {
        if (!out.empty()) out += ' ';
        out += core::mistakeName(m);
    }
    return out;
}

std::string messageOf(const ClassRow& r) {
    return r.result ? checkMessage(*r.result) : core::fill(core::tr("cannot be checked: %s"), {r.error});
}

std::string number(double v, int digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

bool scene(const ClassRow& r) { return r.result && r.result->verdict != core::Verdict::NotTheScene; }

// The summary's label of a row: "right", "normal-matrix", "unexplained", "not of the scene",
// "unreadable".
std::string summaryLabel(const ClassRow& r) {
    if (!r.result) return "unreadable";
    switch (r.result->verdict) {
        case core::Verdict::Correct: return "right";
        case core::Verdict::Mistake: return mistakeOf(r);
        case core::Verdict::Unexplained: return "unexplained";
        case core::Verdict::NotTheScene: return "not of the scene";
    }
    return "";
}

// A summary label as the page shows it: the verdicts' words in the reader's language, a
// mistake's name as it is (summaryLabel's English stays the page's data-label, for a script).
std::string shownLabel(const std::string& label) {
    if (label == "right") return core::trc("verdict", "right");
    if (label == "unexplained") return core::trc("verdict", "unexplained");
    if (label == "not of the scene") return core::trc("verdict", "not of the scene");
    if (label == "unreadable") return core::trc("verdict", "unreadable");
    return label;
}

void write(const std::string& path, const std::string& text) {
    io::writeFileAtomically(path, [&](std::FILE* f) {
        if (std::fwrite(text.data(), 1, text.size(), f) != text.size()) throw std::runtime_error(core::tr("a short write"));
    });
}

constexpr const char* STYLE = R"(body{font:15px/1.4 sans-serif;margin:1.5em;color:#111}
h1{font-size:1.4em}table{border-collapse:collapse;width:100%}
th,td{border-bottom:1px solid #ccc;padding:6px;text-align:left;vertical-align:top}
th.sort{cursor:pointer;text-decoration:underline}
.bar{display:flex;align-items:center;margin:2px 0}.bar span.name{width:14em}
.bar span.fill{background:#3a6ea5;height:1em;margin-right:.5em}
.correct{color:#186a1e;font-weight:bold}.mistake,.unexplained{color:#a11;font-weight:bold}
.not-the-scene,.error{color:#777;font-weight:bold}img{max-width:100%}td.differences img{width:22em;max-width:none})";

constexpr const char* SORT = R"(function sortBy(column){const body=document.querySelector('#rows tbody');
const rows=[...body.querySelectorAll('tr.row')];const key=r=>r.dataset[column]+'\u0000'+r.dataset.student+'\u0000'+r.dataset.file;
const ascending=body.dataset.sorted!==column;rows.sort((a,b)=>ascending?key(a).localeCompare(key(b)):key(b).localeCompare(key(a)));
body.dataset.sorted=ascending?column:'';rows.forEach(r=>body.appendChild(r));})";

}  // namespace

std::vector<std::uint8_t> smallPng(const core::Image& picture, int width) {
    if (picture.width <= width) return io::encodePng(picture);
    const int height = std::max(1, int(std::lround(double(picture.height) * width / picture.width)));
    return io::encodePng(core::shrunk(picture, width, height));
}

std::string verdictName(const ClassRow& row) {
    static constexpr const char* VERDICTS[] = {"correct", "mistake", "unexplained", "not-the-scene"};
    return row.result ? VERDICTS[int(row.result->verdict)] : "error";
}

void writeClassReport(const std::string& path, const std::vector<ClassRow>& rows) {
    // The summary: each label's count, right first, then the mistakes by count, then the rest.
    std::map<std::string, int> counts;
    for (const ClassRow& r : rows) ++counts[summaryLabel(r)];
    std::vector<std::pair<std::string, int>> order(counts.begin(), counts.end());
    const auto rank = [](const std::string& label) {
        return label == "right" ? 0 : label == "unexplained" ? 2 : label == "not of the scene" ? 3 : label == "unreadable" ? 4 : 1;
    };
    std::stable_sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
        return rank(a.first) != rank(b.first) ? rank(a.first) < rank(b.first) : a.second > b.second;
    });
    const int most = std::max(1, std::max_element(order.begin(), order.end(), [](auto a, auto b) { return a.second < b.second; })->second);
    std::ostringstream out;
    // The same words in English for one screenshot as for several ("1 screenshots"); other languages' forms.
    const std::string title = html(core::trn("lightlab check: %d screenshots", "lightlab check: %d screenshots", (long long)rows.size()));
    out << "<!DOCTYPE html>\n<html lang=\"" << core::language() << "\"><head><meta charset=\"utf-8\"><title>" << title
        << "</title>\n<style>" << STYLE << "</style>\n<script>" << SORT << "</script></head><body>\n"
        << "<h1>" << title << "</h1>\n<div id=\"summary\">\n";
    for (const auto& [label, count] : order)
        out << "<div class=\"bar\" data-label=\"" << html(label) << "\" data-count=\"" << count << "\"><span class=\"name\">"
            << html(shownLabel(label)) << "</span><span class=\"fill\" style=\"width:" << number(30.0 * count / most, 2)
            << "em\"></span><span class=\"count\">" << count << "</span></div>\n";
    out << "</div>\n<p>" << core::tr("Click <b>student</b> or <b>verdict</b> to sort the rows.")
        << "</p>\n<table id=\"rows\"><thead><tr>"
        << "<th class=\"sort\" onclick=\"sortBy('student')\">" << html(core::trc("report column", "student"))
        << "</th><th>" << html(core::trc("report column", "screenshot")) << "</th>"
        << "<th class=\"sort\" onclick=\"sortBy('verdict')\">" << html(core::trc("report column", "verdict")) << "</th><th>"
        << html(core::trc("report column", "what it says")) << "</th><th>" << html(core::trc("report column", "found"))
        << "</th><th>" << html(core::trc("report column", "this state cannot show")) << "</th><th>"
        << html(core::trc("report column", "differences")) << "</th></tr></thead><tbody>\n";
    for (const ClassRow& r : rows) {
        const std::string verdict = verdictName(r);
        out << "<tr class=\"row\" data-student=\"" << html(r.submission.student) << "\" data-file=\""
            << html(r.submission.file) << "\" data-verdict=\"" << verdict << "\" data-mistake=\"" << html(mistakeOf(r))
            << "\"><td>" << html(r.submission.student) << "</td><td>";
        if (!r.thumbnail.empty()) out << "<img alt=\"" << html(core::tr("the screenshot")) << "\" src=\"data:image/png;base64," << base64(r.thumbnail) << "\"><br>";
        out << "<small>" << html(std::filesystem::path(r.submission.file).filename().string()) << "</small></td><td class=\"" << verdict << "\">" << html(shownLabel(summaryLabel(r)))
            << "</td><td>" << html(messageOf(r)) << "</td><td>" << (scene(r) ? html(foundText(*r.result)) : "")
            << "</td><td>" << (scene(r) ? html(joined(r.result->hidden)) : "") << "</td><td class=\"differences\">";
        if (!r.differences.empty())
            out << "<img alt=\"" << html(core::tr("yours, lightlab's, the differences")) << "\" src=\"data:image/png;base64," << base64(r.differences) << "\">";
        out << "</td></tr>\n";
    }
    out << "</tbody></table>\n</body></html>\n";
    write(path, out.str());
}

void writeClassCsv(const std::string& path, const std::vector<ClassRow>& rows) {
    std::ostringstream out;
    out << "student,file,verdict,correct,mistake,also_fits,hidden,within,mean_error,message\r\n";
    for (const ClassRow& r : rows) {
        const bool measured = scene(r);
        out << csvField(r.submission.student) << ',' << csvField(r.submission.file) << ',' << verdictName(r) << ','
            << (r.result && r.result->verdict == core::Verdict::Correct ? "true" : "false") << ',' << mistakeOf(r) << ','
            << csvField(r.result && r.result->verdict == core::Verdict::Mistake ? joined(r.result->alsoFits) : "") << ','
            << csvField(measured ? joined(r.result->hidden) : "") << ',' << (measured ? number(r.result->correct.within, 4) : "")
            << ',' << (measured ? number(r.result->correct.meanError, 2) : "") << ',' << csvField(messageOf(r)) << "\r\n";
    }
    write(path, out.str());
}

}  // namespace lightlab::app
