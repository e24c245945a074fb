#include "roughcool/compare/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/output_file.hpp"

extern char** environ;

namespace roughcool::compare {

namespace fs = std::filesystem;

namespace detail {

/// A gnuplot string in double quotes: backslash and quote escaped, line breaks as \n.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

/// A gnuplot string in single quotes (no escapes; a quote is doubled): for file names.
std::string single_quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string number(double x) { return std::isfinite(x) ? fmt::format("{:.10g}", x) : std::string("NaN"); }

/// Runs gnuplot with `args` (no shell), standard input and output on /dev/null; its standard error is returned in
/// `messages`. The exit status, or -1 when gnuplot could not be started.
int run_gnuplot(const std::vector<std::string>& args, std::string& messages) {
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], 2);
  posix_spawn_file_actions_addclose(&actions, pipe_fd[0]);
  posix_spawn_file_actions_addclose(&actions, pipe_fd[1]);
  std::vector<std::string> argv_text{"gnuplot"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fd[1]);
  messages.clear();
  if (spawned != 0) {
    close(pipe_fd[0]);
    return -1;
  }
  char buffer[4096];
  for (;;) {
    const ssize_t got = read(pipe_fd[0], buffer, sizeof buffer);
    if (got > 0) {
      messages.append(buffer, static_cast<std::size_t>(got));
      continue;
    }
    if (got < 0 && errno == EINTR) continue;
    break;
  }
  close(pipe_fd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  // A shell-less spawn of a missing program exits 127 where the C library reports it that way.
  if (!WIFEXITED(status)) return -1;
  return WEXITSTATUS(status) == 127 ? -1 : WEXITSTATUS(status);
}

/// The line of gnuplot's messages that says what failed: it echoes the failing command, underlines it with '^' and
/// then writes '"FILE" line N: MESSAGE'. That line, or else the last line that says anything.
std::string first_message(const std::string& messages) {
  std::string last;
  std::size_t start = 0;
  while (start < messages.size()) {
    std::size_t end = messages.find('\n', start);
    if (end == std::string::npos) end = messages.size();
    std::string line = messages.substr(start, end - start);
    start = end + 1;
    const auto first = line.find_first_not_of(" \t^");
    if (first == std::string::npos) continue;
    line = line.substr(first);
    const auto at = line.find("line ");
    if (at != std::string::npos && at + 5 < line.size() && std::isdigit(static_cast<unsigned char>(line[at + 5])) &&
        line.find(':', at) != std::string::npos)
      return line;
    last = line;
  }
  return last.empty() ? std::string("no message") : last;
}

bool is_png(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char head[8] = {};
  in.read(head, 8);
  return in.gcount() == 8 && std::memcmp(head, "\x89PNG\r\n\x1a\n", 8) == 0;
}

}  // namespace detail

namespace {

using detail::number;
using detail::quoted;

/// The values a curve would draw on one axis (finite, and positive on a log axis).
struct Span {
  double min_positive = INFINITY, max_positive = 0;
  bool any = false;
};

void check_curve(const Plot& plot, const Curve& c) {
  if (c.data >= plot.data.size())
    throw InvalidParameter("plot curve data", fmt::format("an index < {}", plot.data.size()), c.data);
  const int cols = static_cast<int>(plot.data[c.data].columns.size());
  for (const int col : {c.x, c.y})
    if (col < 1 || col > cols) throw InvalidParameter("plot curve column", fmt::format("in [1, {}]", cols), col);
  if (c.style == CurveStyle::error_bars && (c.error < 1 || c.error > cols))
    throw InvalidParameter("plot curve error column", fmt::format("in [1, {}]", cols), c.error);
}

Span positive_span(const Plot& plot, const Panel& p, bool y_axis) {
  Span s;
  for (const auto& c : p.curves)
    for (const auto& row : plot.data[c.data].rows) {
      const double v = row[static_cast<std::size_t>((y_axis ? c.y : c.x) - 1)];
      if (std::isfinite(v) && v > 0) {
        s.min_positive = std::min(s.min_positive, v);
        s.max_positive = std::max(s.max_positive, v);
        s.any = true;
      }
    }
  return s;
}

bool resolve_log(const Plot& plot, const Panel& p, AxisScale scale, bool y_axis) {
  if (scale != AxisScale::automatic) return scale == AxisScale::log;
  const Span s = positive_span(plot, p, y_axis);
  return s.any && s.max_positive >= 100.0 * s.min_positive;
}

/// Whether the curve has a point gnuplot can draw on these axes.
bool drawable(const Plot& plot, const Curve& c, bool log_x, bool log_y) {
  for (const auto& row : plot.data[c.data].rows) {
    const double x = row[static_cast<std::size_t>(c.x - 1)], y = row[static_cast<std::size_t>(c.y - 1)];
    if (std::isfinite(x) && std::isfinite(y) && (!log_x || x > 0) && (!log_y || y > 0)) return true;
  }
  return false;
}

std::string curve_spec(const Curve& c) {
  const std::string src = fmt::format("$data{}", c.data);
  const std::string title = c.title.empty() ? std::string("notitle") : "title " + quoted(c.title) + " noenhanced";
  switch (c.style) {
    case CurveStyle::lines:
      return fmt::format("{} using {}:{} with lines lw {} lc {} dt {} {}", src, c.x, c.y, c.width, c.colour, c.dash,
                         title);
    case CurveStyle::points:
      return fmt::format("{} using {}:{} with points pt {} ps 0.7 lc {} {}", src, c.x, c.y, 6 + 2 * (c.dash - 1),
                         c.colour, title);
    case CurveStyle::error_bars:
      return fmt::format("{} using {}:{}:{} with yerrorbars pt 7 ps 0.6 lc {} {}", src, c.x, c.y, c.error, c.colour,
                         title);
    case CurveStyle::steps:
      return fmt::format("{} using {}:{} with histeps lw {} lc {} dt {} {}", src, c.x, c.y, c.width, c.colour,
                         c.dash, title);
  }
  return {};
}

std::string range(double lo, double hi) {
  return fmt::format("[{}:{}]", std::isfinite(lo) ? number(lo) : "*", std::isfinite(hi) ? number(hi) : "*");
}

/// "key: value" items of the provenance short enough for a footnote; long texts stay in the script's header.
std::string footnote(const Plot& plot, std::size_t width) {
  std::vector<std::string> items;
  for (auto it = plot.provenance.fields().begin(); it != plot.provenance.fields().end(); ++it) {
    const std::string v = it->is_string() ? it->get<std::string>() : it->dump();
    if (v.size() > 40) continue;
    items.push_back(fmt::format("{}: {}", it.key(), v));
  }
  items.push_back("all parameters: the .gp file beside this image");
  std::string text, line;
  for (const auto& item : items) {
    if (!line.empty() && line.size() + item.size() + 2 > width) {
      text += (text.empty() ? "" : "\n") + line;
      line.clear();
    }
    line += (line.empty() ? "" : ", ") + item;
  }
  if (!line.empty()) text += (text.empty() ? "" : "\n") + line;
  return text;
}

}  // namespace

std::string plot_script_path(const std::string& png) { return fs::path(png).replace_extension(".gp").string(); }

bool gnuplot_available() {
  std::string messages;
  return detail::run_gnuplot({"-d", "-e", "set terminal pngcairo"}, messages) == 0;
}

void check_plot_target(const std::string& png, const std::string& option) {
  const fs::path p(png);
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".png" || p.stem().empty())
    throw InputError(fmt::format("{}: '{}' is not a file name ending in .png", option, png));
  std::error_code ec;
  if (fs::is_directory(p, ec)) throw InputError(fmt::format("{}: '{}' is a directory", option, png));
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("{}: cannot write '{}': no directory '{}'", option, png, dir.string()));
  if (access(dir.c_str(), W_OK) != 0)
    throw InputError(fmt::format("{}: cannot write '{}': {}", option, png, std::strerror(errno)));
  std::string messages;
  const int rc = detail::run_gnuplot({"-d", "-e", "set terminal pngcairo"}, messages);
  if (rc < 0)
    throw InputError(fmt::format("{} needs gnuplot, which is not installed (no 'gnuplot' on the PATH; Debian: "
                                 "apt-get install gnuplot-nox)", option));
  if (rc != 0)
    throw InputError(fmt::format("{} needs gnuplot's pngcairo terminal, which this gnuplot lacks (Debian: apt-get "
                                 "install gnuplot-nox)", option));
}

std::string gnuplot_script(const Plot& plot, const std::string& png) {
  for (const auto& p : plot.panels)
    for (const auto& c : p.curves) check_curve(plot, c);
  const int n = std::max<int>(1, static_cast<int>(plot.panels.size()));
  const int cols = plot.columns > 0 ? std::min(plot.columns, n) : (n <= 3 ? n : 2);
  const int rows = (n + cols - 1) / cols;
  const int width = cols == 1 ? 800 : cols * 560;
  const std::string foot = footnote(plot, static_cast<std::size_t>(width / 6));
  const int foot_lines = 1 + static_cast<int>(std::count(foot.begin(), foot.end(), '\n'));
  const int foot_px = 14 * foot_lines + 12;
  const int height = rows * 430 + 70 + foot_px;
  const std::string name = fs::path(png).filename().string();

  std::string s = fmt::format("# {}\n", plot.title);
  s += plot.provenance.lines("# ");
  s += fmt::format("# Draw again: gnuplot {} (writes {} in the current directory);\n"
                   "#   another file: gnuplot -e \"outfile='other.png'\" {}\n",
                   fs::path(plot_script_path(png)).filename().string(), name,
                   fs::path(plot_script_path(png)).filename().string());
  for (std::size_t i = 0; i < plot.data.size(); ++i) {
    const auto& d = plot.data[i];
    std::string cols_text;
    for (const auto& c : d.columns) cols_text += (cols_text.empty() ? "" : " ") + c;
    s += fmt::format("# $data{}: {} rows, columns {}\n", i, d.rows.size(), cols_text);
  }
  for (std::size_t i = 0; i < plot.data.size(); ++i) {
    s += fmt::format("$data{} << EOD\n", i);
    for (const auto& row : plot.data[i].rows) {
      std::string line;
      for (const double x : row) line += (line.empty() ? "" : " ") + number(x);
      s += line + "\n";
    }
    s += "EOD\n";
  }
  s += fmt::format("if (!exists(\"outfile\")) outfile = {}\n", detail::single_quoted(name));
  s += "set encoding utf8\n";
  s += fmt::format("set terminal pngcairo enhanced size {},{} font ',10'\nset output outfile\n", width, height);
  const double H = height, W = width;
  s += fmt::format("set multiplot layout {},{} title {} noenhanced font ',12' margins {:.4f},{:.4f},{:.4f},{:.4f} "
                   "spacing {:.4f},{:.4f}\n",
                   rows, cols, quoted(plot.title), 75 / W, 1 - 20 / W, (foot_px + 50) / H, 1 - 75 / H, 85 / W,
                   85 / H);
  bool first = true;
  for (const auto& p : plot.panels) {
    const bool log_x = resolve_log(plot, p, p.x_scale, false), log_y = resolve_log(plot, p, p.y_scale, true);
    s += "\nunset logscale\nunset arrow\nset grid\nset format x '% h'\nset format y '% h'\n";
    s += "unset label\n";
    if (first)
      s += fmt::format("set label 1000 {} at screen 0.01, screen {:.4f} left font ',8' noenhanced\n", quoted(foot),
                       (foot_px - 6) / H);
    s += fmt::format("set title {} noenhanced\nset xlabel {} noenhanced\nset ylabel {} noenhanced\n",
                     quoted(p.title), quoted(p.x_label), quoted(p.y_label));
    s += fmt::format("set key {} noenhanced\n", p.key);
    for (const auto& [log, axis] : {std::pair{log_x, 'x'}, std::pair{log_y, 'y'}}) {
      if (!log) continue;
      s += fmt::format("set logscale {}\n", axis);
      const Span span = positive_span(plot, p, axis == 'y');
      if (span.any && span.max_positive >= 1e3 * span.min_positive) s += fmt::format("set format {} '10^{{%L}}'\n", axis);
    }
    s += fmt::format("set xrange {}\nset yrange {}\n", range(p.x_min, p.x_max), range(p.y_min, p.y_max));
    int label = 1;
    for (const auto& l : p.labels)
      s += fmt::format("set label {} {} at {},{} center front noenhanced\n", label++, quoted(l.text), number(l.x),
                       number(l.y));
    std::vector<std::string> specs;
    std::string not_drawn;
    for (const auto& c : p.curves) {
      if (drawable(plot, c, log_x, log_y))
        specs.push_back(curve_spec(c));
      else
        not_drawn += (not_drawn.empty() ? "" : ", ") + c.title;
    }
    const bool nothing = specs.empty();
    if (!not_drawn.empty())
      s += fmt::format("set label {} {} at graph 0.02, graph 0.04 left front font ',8' noenhanced\n", label++,
                       quoted(fmt::format("no value to draw{}: {}", log_x || log_y ? " on these log axes" : "",
                                          not_drawn)));
    if (std::isfinite(p.y_line) && (!log_y || p.y_line > 0))
      specs.push_back(number(p.y_line) + " with lines lc rgb 'gray40' lw 1 notitle");
    if (nothing) {
      // Nothing to draw: an empty frame that says so (gnuplot refuses a plot without a valid point).
      s += "unset logscale\nset xrange [0:1]\nset yrange [0:1]\nunset key\n";
      s += "set label 999 'nothing to draw' at graph 0.5, graph 0.5 center\nplot 2 notitle\n";
    } else {
      s += "plot ";
      for (std::size_t i = 0; i < specs.size(); ++i) s += (i ? ", \\\n     " : "") + specs[i];
      s += "\n";
    }
    first = false;
  }
  s += "unset multiplot\n";
  return s;
}

void write_plot_script(const Plot& plot, const std::string& png) {
  write_file_atomically(plot_script_path(png), gnuplot_script(plot, png));
}

std::string write_plot(const Plot& plot, const std::string& png) {
  const std::string script = plot_script_path(png);
  write_plot_script(plot, png);
  const std::string tmp = png + ".tmp";
  std::string messages;
  std::string gp_file = script;
  if (!gp_file.empty() && gp_file.front() == '-') gp_file = "./" + gp_file;
  const int rc =
      detail::run_gnuplot({"-d", "-e", "outfile=" + detail::single_quoted(tmp), gp_file}, messages);
  const auto fail = [&](const std::string& why) {
    std::remove(tmp.c_str());
    std::remove(script.c_str());
    throw InputError(fmt::format("cannot draw '{}': {}", png, why));
  };
  if (rc < 0) fail("gnuplot is not installed (no 'gnuplot' on the PATH)");
  if (rc != 0) fail("gnuplot: " + detail::first_message(messages));
  if (!detail::is_png(tmp)) fail("gnuplot wrote no PNG image");
  if (std::rename(tmp.c_str(), png.c_str()) != 0) fail(std::strerror(errno));
  return messages;
}

}  // namespace roughcool::compare
