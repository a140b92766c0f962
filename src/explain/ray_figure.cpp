// The ray's figure: an axis of t on top, the view across the ray below, a legend beside it.
#include "explain/ray_figure.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <vector>

#include "core/numeric.h"
#include "explain/explanation.h"
#include "explain/number_text.h"
#include "intersect/queries.h"

namespace strahl {

namespace {

using Out = std::back_insert_iterator<std::string>;

// Sizes in SVG pixels. Labels are monospace, so their width follows from their length.
constexpr double kWidth = 1000.0;
constexpr double kAxisLeft = 70.0, kAxisRight = 940.0;
constexpr double kCharWidth = 6.7;  ///< of the 11-pixel monospace font
constexpr double kLineHeight = 13.0;
constexpr int kMaxLabelled = 24;  ///< crossings labelled on the axis; the text lists them all
constexpr int kViewCells = 300;   ///< the side view's lines across its longer side
constexpr double kViewWidth = 600.0, kViewHeight = 420.0;

/// Text for XML: the five special characters escaped; control characters and bytes that are
/// not UTF-8 (a label can hold any byte) become '?', so the document stays well-formed.
std::string xml(const std::string& s) {
    std::string r;
    for (size_t i = 0; i < s.size();) {
        auto c = static_cast<unsigned char>(s[i]);
        if (c < 0x80) {
            switch (c) {
                case '&': r += "&amp;"; break;
                case '<': r += "&lt;"; break;
                case '>': r += "&gt;"; break;
                case '"': r += "&quot;"; break;
                case '\'': r += "&apos;"; break;
                default: r += c < 0x20 ? '?' : static_cast<char>(c);
            }
            ++i;
            continue;
        }
        // A UTF-8 sequence: its length from the lead byte, shortest forms and no surrogates.
        size_t n = c >= 0xC2 && c <= 0xDF   ? 2
                   : c >= 0xE0 && c <= 0xEF ? 3
                   : c >= 0xF0 && c <= 0xF4 ? 4
                                            : 0;
        bool ok = n > 0 && i + n <= s.size();
        for (size_t k = 1; ok && k < n; ++k)
            ok = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
        if (ok && n >= 3) {
            auto c1 = static_cast<unsigned char>(s[i + 1]);
            if (c == 0xE0 && c1 < 0xA0) ok = false;   // overlong
            if (c == 0xED && c1 >= 0xA0) ok = false;  // a surrogate
            if (c == 0xF0 && c1 < 0x90) ok = false;   // overlong
            if (c == 0xF4 && c1 >= 0x90) ok = false;  // beyond U+10FFFF
        }
        if (!ok) {
            r += '?';
            ++i;
            continue;
        }
        r.append(s, i, n);
        i += n;
    }
    return r;
}

/// Numbers on the figure have six digits.
std::string num(double v) {
    return number_text(v, 6);
}

std::string vec(const Vec3& v) {
    return vector_text(v, 6);
}

const char* color_of(PieceCategory c) {
    switch (c) {
        case PieceCategory::to_first_entry: return "#1f77b4";
        case PieceCategory::inside: return "#d62728";
        case PieceCategory::inside_with_touches: return "#ff7f0e";
        case PieceCategory::after_last_exit: return "#2ca02c";
        case PieceCategory::touches_only: return "#9467bd";
        case PieceCategory::miss: return "#7f7f7f";
        case PieceCategory::between: return "#17becf";
        case PieceCategory::inside_from_start: return "#8c564b";
        case PieceCategory::inside_to_infinity: return "#bcbd22";
        case PieceCategory::surfaces_only: return "#393b79";
    }
    return "#000000";
}
constexpr const char* kTouchColor = "#e377c2";

/// Tints for the objects the ray crosses, in the order it meets them; every other object is
/// grey.
constexpr const char* kObjectTints[] = {"#4e79a7", "#e15759", "#59a14f", "#f28e2b", "#b07aa1",
                                        "#76b7b2", "#edc948", "#ff9da7", "#9c755f"};
constexpr const char* kOtherObjects = "#b0b0b0";

/// The short tag of a piece on the axis: its letter, or a word where the sheet has none.
std::string tag(PieceCategory c) {
    if (char letter = sheet_letter(c)) return std::string(1, letter) + ")";
    switch (c) {
        case PieceCategory::inside_from_start: return "inside from start";
        case PieceCategory::inside_to_infinity: return "inside to inf";
        case PieceCategory::surfaces_only: return "surfaces only";
        default: return "?";
    }
}

double text_width(const std::string& s) {
    // Columns, not bytes: a UTF-8 continuation byte adds none.
    size_t columns = 0;
    for (char c : s) columns += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    return static_cast<double>(columns) * kCharWidth;
}

/// Rows of labels that must not overlap: each label goes into the first row with room.
struct Rows {
    std::vector<double> right;  ///< the right edge of each row's last label
    int place(double left, double width, int max_rows) {
        for (size_t r = 0; r < right.size(); ++r)
            if (left > right[r] + 8.0) {
                right[r] = left + width;
                return static_cast<int>(r);
            }
        if (static_cast<int>(right.size()) < max_rows) {
            right.push_back(left + width);
            return static_cast<int>(right.size()) - 1;
        }
        right.back() = std::max(right.back(), left + width);
        return max_rows - 1;
    }
};

void text(Out out, double x, double y, const std::string& s, const char* extra = "") {
    fmt::format_to(out, "<text x=\"{:.1f}\" y=\"{:.1f}\"{}>{}</text>\n", x, y, extra, xml(s));
}

struct Layout {
    double t_end = 1.0;  ///< the axis ends here (pieces running on are drawn to it, with arrows)
};

double axis_x(const Layout& l, double t) {
    return kAxisLeft + (kAxisRight - kAxisLeft) * std::min(t, l.t_end) / l.t_end;
}

Layout layout(const Scene& scene, const RayPath& path) {
    Layout l;
    double last = 0.0;
    for (const ExplainedCrossing& c : path.crossings)
        if (std::isfinite(c.t)) last = std::max(last, c.t);
    if (last > 0.0) {
        l.t_end = 1.15 * last;
        return l;
    }
    // Nothing ahead to show: as far as the scene's bounded objects reach from the start.
    double reach = 0.0;
    for (const Primitive& p : scene.primitives) {
        Bounds b = bounds(p.shape);
        if (!b.finite()) continue;
        for (int k = 0; k < 8; ++k) {
            Vec3 corner{k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
            reach = std::max(reach, glm::length(corner - path.ray.origin));
        }
    }
    double speed = glm::length(path.ray.dir);
    l.t_end = reach > 0.0 ? reach / speed : 1.0;
    return l;
}

/// The axis of t: pieces as coloured bars with their lengths above, crossings marked and
/// labelled below. Returns the height used below `top`.
double axis_panel(Out out, const Scene& scene, const RayPath& path, const Layout& l, double top) {
    text(out, 20, top,
         "Along the ray: t in units of its direction (|dir| = " + num(glm::length(path.ray.dir)) +
             "), lengths in scene units",
         " class=\"heading\"");
    const double y = top + 70.0;  // the axis
    // Lengths above the bars, in up to three rows.
    Rows above;
    for (const RayPiece& p : path.pieces) {
        double x0 = axis_x(l, p.t0), x1 = axis_x(l, p.t1);
        fmt::format_to(out,
                       "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"12\" "
                       "fill=\"{}\"/>\n",
                       x0, y - 6.0, std::max(x1 - x0, 1.0), color_of(p.category));
        if (std::isinf(p.t1) || p.t1 > l.t_end)
            fmt::format_to(out, "<path d=\"M {:.1f} {:.1f} l 12 10 l -12 10 z\" fill=\"{}\"/>\n",
                           kAxisRight, y - 10.0, color_of(p.category));
        std::string label =
            tag(p.category) + " " + (std::isinf(p.t1) ? std::string("to infinity") : num(p.length));
        double w = text_width(label);
        double left =
            std::clamp(0.5 * (x0 + std::min(x1, kAxisRight)) - 0.5 * w, 4.0, kWidth - 4.0 - w);
        int row = above.place(left, w, 3);
        text(out, left, y - 14.0 - 14.0 * row, label);
    }
    // The start, then the crossings.
    fmt::format_to(out,
                   "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"8\" height=\"8\" fill=\"#000\"/>\n",
                   kAxisLeft - 4.0, y - 4.0);
    text(out, kAxisLeft - 8.0 - text_width("start"), y + 4.0, "start");
    Rows below;
    std::string labels;
    Out label_out(labels);
    int labelled = 0, rows = 0;
    const double row_height = 4.0 * kLineHeight + 10.0;
    for (const ExplainedCrossing& c : path.crossings) {
        if (!std::isfinite(c.t)) continue;
        double x = axis_x(l, c.t);
        const char* fill = c.kind == CrossingKind::enter  ? "#000000"
                           : c.kind == CrossingKind::exit ? "#ffffff"
                                                          : kTouchColor;
        fmt::format_to(out,
                       "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" "
                       "stroke=\"#333\"/>\n<circle cx=\"{0:.1f}\" cy=\"{3:.1f}\" r=\"5\" "
                       "fill=\"{4}\" stroke=\"#000\" stroke-width=\"1.5\"/>\n",
                       x, y - 12.0, y + 12.0, y, fill);
        if (labelled == kMaxLabelled) continue;
        ++labelled;
        std::vector<std::string> lines{
            fmt::format("{} t = {}", c.kind == CrossingKind::touch ? "h) touch" : to_string(c.kind),
                        num(c.t)),
            vec(c.point), object_name(scene, c.prim)};
        if (c.probe)
            lines.push_back(
                fmt::format("F = {:.3g}", c.probe->value == 0.0 ? 0.0 : c.probe->value));
        double w = 0.0;
        for (const std::string& s : lines) w = std::max(w, text_width(s));
        double left = std::clamp(x - 4.0, 4.0, kWidth - 4.0 - w);
        int row = below.place(left, w, 8);
        rows = std::max(rows, row + 1);
        double label_top = y + 30.0 + row_height * row;
        fmt::format_to(out,
                       "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" "
                       "stroke=\"#999\" stroke-dasharray=\"2 2\"/>\n",
                       x, y + 12.0, label_top);
        // On a white ground, drawn after every leader line, so no line runs through a label.
        fmt::format_to(label_out,
                       "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                       "fill=\"#ffffff\"/>\n",
                       left - 2.0, label_top + 2.0, w + 4.0,
                       kLineHeight * static_cast<double>(lines.size()) + 3.0);
        for (size_t k = 0; k < lines.size(); ++k)
            text(label_out, left, label_top + kLineHeight * static_cast<double>(k + 1), lines[k]);
    }
    fmt::format_to(out, "{}", labels);
    double bottom = y + 30.0 + row_height * rows;
    int finite = static_cast<int>(std::count_if(path.crossings.begin(), path.crossings.end(),
                                                [](const auto& c) { return std::isfinite(c.t); }));
    if (finite > labelled) {
        text(out, 20, bottom + 10.0,
             fmt::format("{} more crossings are marked but not labelled: the text of strahl ray "
                         "lists them all",
                         finite - labelled));
        bottom += 20.0;
    }
    if (path.crossings.empty()) {
        text(out, kAxisLeft, y + 34.0, "the ray crosses nothing");
        bottom = y + 40.0;
    }
    return bottom - top;
}

/// The objects and the ray seen along a world axis: a cell is an object's where the line
/// through the cell's centre along the axis crosses it. Fills `crossed` with the objects the
/// ray crosses, in order, and `filling` with those left out because they cover the view.
double view_panel(Out out, const Scene& scene, const Bvh& bvh, const RayPath& path, const Layout& l,
                  double top, std::vector<int>& crossed, std::vector<int>& filling) {
    const Ray& ray = path.ray;
    int k = 0;
    Vec3 d = glm::abs(ray.dir);
    if (d.y < d[k]) k = 1;
    if (d.z < d[k]) k = 2;
    const int u = (k + 1) % 3, v = (k + 2) % 3;
    const char* names[] = {"x", "y", "z"};
    text(out, 20, top,
         fmt::format("Seen along the {} axis (from +{}): the objects, and the ray projected",
                     names[k], names[k]),
         " class=\"heading\"");

    // The window: the ray's drawn part, widened by 30 % of its size, at most 2:1.
    Vec3 a = ray.origin, b = ray.at(l.t_end);
    double u0 = std::min(a[u], b[u]), u1 = std::max(a[u], b[u]);
    double v0 = std::min(a[v], b[v]), v1 = std::max(a[v], b[v]);
    double size = std::max({u1 - u0, v1 - v0, kNonZeroSize});
    double pad = 0.3 * size;
    u0 -= pad, u1 += pad, v0 -= pad, v1 += pad;
    auto widen = [](double& lo, double& hi, double want) {
        double c = 0.5 * (lo + hi);
        if (hi - lo < want) lo = c - 0.5 * want, hi = c + 0.5 * want;
    };
    widen(v0, v1, 0.5 * (u1 - u0));
    widen(u0, u1, 0.5 * (v1 - v0));
    double scale = std::min(kViewWidth / (u1 - u0), kViewHeight / (v1 - v0));
    const double left = 40.0, plot_top = top + 20.0;
    const double w = (u1 - u0) * scale, h = (v1 - v0) * scale;
    auto px = [&](double cu) { return left + (cu - u0) * scale; };
    auto py = [&](double cv) { return plot_top + (v1 - cv) * scale; };

    fmt::format_to(out,
                   "<clipPath id=\"view\"><rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
                   "height=\"{:.1f}\"/></clipPath>\n<rect x=\"{:.1f}\" y=\"{:.1f}\" "
                   "width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#fafafa\" stroke=\"#666\"/>\n"
                   "<g clip-path=\"url(#view)\">\n",
                   left, plot_top, w, h, left, plot_top, w, h);

    // The objects: runs of cells along each row, one rectangle per object and run.
    for (const ExplainedCrossing& c : path.crossings)
        if (std::find(crossed.begin(), crossed.end(), c.prim) == crossed.end())
            crossed.push_back(c.prim);
    auto tint = [&](int prim) {
        auto it = std::find(crossed.begin(), crossed.end(), prim);
        size_t i = static_cast<size_t>(it - crossed.begin());
        return it == crossed.end() ? kOtherObjects : kObjectTints[i % std::size(kObjectTints)];
    };
    // An unbounded object that every corner's line crosses (a plane seen from above) would
    // cover the whole view: it is left out, and the legend says so.
    auto crossed_along = [&](double cu, double cv, std::vector<int>& prims) {
        Vec3 o{0.0};
        o[u] = cu;
        o[v] = cv;
        Vec3 dir{0.0};
        dir[k] = 1.0;
        CrossingList line;
        all_crossings(scene, &bvh, Ray{o, dir}, line);
        prims.clear();
        for (const Crossing& c : line)
            if (c.kind != CrossingKind::touch) prims.push_back(c.prim);
        std::sort(prims.begin(), prims.end());
        prims.erase(std::unique(prims.begin(), prims.end()), prims.end());
    };
    std::vector<int> corner[4];
    crossed_along(u0, v0, corner[0]);
    crossed_along(u1, v0, corner[1]);
    crossed_along(u0, v1, corner[2]);
    crossed_along(u1, v1, corner[3]);
    for (int prim : corner[0]) {
        bool everywhere = !bounds(scene.primitives[static_cast<size_t>(prim)].shape).finite();
        for (int c = 1; c < 4 && everywhere; ++c)
            everywhere = std::binary_search(corner[c].begin(), corner[c].end(), prim);
        if (everywhere) filling.push_back(prim);
    }
    const double cell = std::max(u1 - u0, v1 - v0) / kViewCells;
    const int cols = static_cast<int>(std::ceil((u1 - u0) / cell));
    const int rows = static_cast<int>(std::ceil((v1 - v0) / cell));
    std::string runs;
    Out run_out(runs);
    for (int r = 0; r < rows; ++r) {
        double cv = v1 - (r + 0.5) * cell;
        std::map<int, int> open;  // object -> first column of its run
        auto close = [&](int prim, int from, int to) {
            fmt::format_to(run_out,
                           "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
                           "fill=\"{}\"/>\n",
                           px(u0 + from * cell), py(v1 - r * cell), (to - from) * cell * scale,
                           cell * scale, tint(prim));
        };
        for (int col = 0; col <= cols; ++col) {
            std::vector<int> here;
            if (col < cols) {
                crossed_along(u0 + (col + 0.5) * cell, cv, here);
                here.erase(std::remove_if(here.begin(), here.end(),
                                          [&](int prim) {
                                              return std::find(filling.begin(), filling.end(),
                                                               prim) != filling.end();
                                          }),
                           here.end());
            }
            for (auto it = open.begin(); it != open.end();) {
                if (!std::binary_search(here.begin(), here.end(), it->first)) {
                    close(it->first, it->second, col);
                    it = open.erase(it);
                } else {
                    ++it;
                }
            }
            for (int prim : here) open.emplace(prim, col);
        }
    }
    fmt::format_to(out, "<g fill-opacity=\"0.45\">\n{}</g>\n", runs);

    // The ray: its pieces in their colours, the start, the crossings with their t.
    for (const RayPiece& p : path.pieces) {
        Vec3 s = ray.at(p.t0), e = ray.at(std::min(p.t1, l.t_end));
        fmt::format_to(
            out,
            "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
            "stroke-width=\"3\"/>\n",
            px(s[u]), py(s[v]), px(e[u]), py(e[v]), color_of(p.category));
    }
    fmt::format_to(out,
                   "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"8\" height=\"8\" fill=\"#000\"/>\n",
                   px(a[u]) - 4.0, py(a[v]) - 4.0);
    int n = 0;
    std::vector<Vec2> placed;
    for (const ExplainedCrossing& c : path.crossings) {
        if (!std::isfinite(c.t)) continue;
        Vec3 p = ray.at(c.t);
        const char* fill = c.kind == CrossingKind::enter  ? "#000000"
                           : c.kind == CrossingKind::exit ? "#ffffff"
                                                          : kTouchColor;
        fmt::format_to(
            out, "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" stroke=\"#000\"/>\n",
            px(p[u]), py(p[v]), fill);
        // A label too near one already placed is left out: the axis above has them all.
        double lx = px(p[u]) + 6.0, ly = py(p[v]) + (n % 2 == 0 ? -6.0 : 14.0);
        bool crowded = std::any_of(placed.begin(), placed.end(), [&](const Vec2& q) {
            return std::abs(q.x - lx) < 50.0 && std::abs(q.y - ly) < 11.0;
        });
        if (n < kMaxLabelled && !crowded) {
            text(out, lx, ly, "t = " + num(c.t), " font-size=\"10\"");
            placed.push_back({lx, ly});
        }
        ++n;
    }
    fmt::format_to(out, "</g>\n");
    // Where the window lies, and which way its axes point.
    text(out, left, plot_top + h + 16.0,
         fmt::format("{} from {} to {} (right), {} from {} to {} (up)", names[u], num(u0), num(u1),
                     names[v], num(v0), num(v1)));
    return h + 40.0;
}

double legend(Out out, const Scene& scene, const RayPath& path, const std::vector<int>& crossed,
              const std::vector<int>& filling, double x, double top) {
    double y = top;
    text(out, x, y, "Pieces (the sheet's categories)", " class=\"heading\"");
    auto present = [&](PieceCategory c) {
        return std::any_of(path.pieces.begin(), path.pieces.end(),
                           [&](const RayPiece& p) { return p.category == c; });
    };
    auto swatch = [&](const char* color, const std::string& label, bool on_ray) {
        y += 17.0;
        fmt::format_to(out,
                       "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"14\" height=\"10\" fill=\"{}\"/>\n",
                       x, y - 9.0, color);
        text(out, x + 20.0, y, label, on_ray ? " font-weight=\"bold\"" : " fill=\"#777\"");
    };
    for (PieceCategory c :
         {PieceCategory::to_first_entry, PieceCategory::inside, PieceCategory::inside_with_touches,
          PieceCategory::after_last_exit, PieceCategory::touches_only, PieceCategory::miss,
          PieceCategory::between})
        swatch(color_of(c), labelled(c), present(c));
    bool touch = std::any_of(path.crossings.begin(), path.crossings.end(),
                             [](const auto& c) { return c.kind == CrossingKind::touch; });
    swatch(kTouchColor, std::string(1, kTouchLetter) + ") a touch point", touch);
    for (PieceCategory c : {PieceCategory::inside_from_start, PieceCategory::inside_to_infinity,
                            PieceCategory::surfaces_only})
        if (present(c)) swatch(color_of(c), to_string(c), true);
    y += 17.0;
    text(out, x, y, "bold: on this ray", " fill=\"#777\"");
    y += 24.0;
    text(out, x, y, "Crossings", " class=\"heading\"");
    auto marker = [&](const char* fill, const char* label) {
        y += 17.0;
        fmt::format_to(out,
                       "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"{}\" stroke=\"#000\" "
                       "stroke-width=\"1.5\"/>\n",
                       x + 7.0, y - 4.0, fill);
        text(out, x + 20.0, y, label);
    };
    marker("#000000", "enter");
    marker("#ffffff", "exit");
    marker(kTouchColor, "touch");
    y += 24.0;
    text(out, x, y, "Objects the ray crosses", " class=\"heading\"");
    size_t shown = std::min(crossed.size(), std::size(kObjectTints));
    for (size_t i = 0; i < shown; ++i) {
        y += 17.0;
        fmt::format_to(out,
                       "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"14\" height=\"10\" fill=\"{}\" "
                       "fill-opacity=\"0.45\"/>\n",
                       x, y - 9.0, kObjectTints[i]);
        text(out, x + 20.0, y, object_name(scene, crossed[i]));
    }
    if (crossed.empty()) {
        y += 17.0;
        text(out, x, y, "none");
    }
    y += 17.0;
    fmt::format_to(out,
                   "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"14\" height=\"10\" fill=\"{}\" "
                   "fill-opacity=\"0.45\"/>\n",
                   x, y - 9.0, kOtherObjects);
    text(out, x + 20.0, y,
         crossed.size() > shown ? "further objects (the text names them)" : "other objects");
    for (int prim : filling) {
        y += 17.0;
        text(out, x, y, object_name(scene, prim) + " fills the view: not drawn");
    }
    return y - top;
}

}  // namespace

std::string ray_figure_svg(const Scene& scene, const Bvh& bvh, const RayPath& path,
                           const std::string& title) {
    const Layout l = layout(scene, path);
    std::string body;
    Out out(body);
    text(out, 20, 28, "strahl ray: " + title, " class=\"title\"");
    text(out, 20, 48,
         "from " + vec(path.ray.origin) + " along " + vec(path.ray.dir) +
             (path.starts_inside ? "; the ray starts inside a solid" : ""));
    double y = 80.0;
    y += axis_panel(out, scene, path, l, y) + 30.0;
    std::vector<int> crossed, filling;
    double view = view_panel(out, scene, bvh, path, l, y, crossed, filling);
    double side = legend(out, scene, path, crossed, filling, 690.0, y);
    double height = y + std::max(view, side) + 30.0;
    std::string svg;
    Out doc(svg);
    fmt::format_to(doc,
                   "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                   "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0:.0f}\" "
                   "height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"monospace\" "
                   "font-size=\"11\">\n"
                   "<style>.title {{ font-size: 15px; font-weight: bold; }} "
                   ".heading {{ font-size: 12px; font-weight: bold; }}</style>\n"
                   "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n",
                   kWidth, height);
    svg += body;
    svg += "</svg>\n";
    return svg;
}

}  // namespace strahl
