// Running gnuplot: the script written beside the figures (so a researcher can restyle them), the
// process started in that folder with what it prints kept for the error message.
#include "experiments/gnuplot.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {

namespace fs = std::filesystem;

namespace {

// Print sizes: fonts of 11 pt on a 7-inch-wide PDF stay legible in a two-column paper's full
// width; the SVG is drawn for a screen at 14 px.
std::string terminals_and_body(const GnuplotFigure& f) {
  const double aspect = static_cast<double>(f.height_px) / f.width_px;
  std::ostringstream s;
  s << "reset\n"
    << "set terminal svg size " << f.width_px << "," << f.height_px
    << " dynamic enhanced font 'DejaVu Sans,14' linewidth 1.2 background rgb 'white'\n"
    << "set output '" << f.name << ".svg'\n"
    << f.body << "\nunset output\n"
    << "reset\n"
    << "set terminal pdfcairo size 7in," << 7.0 * aspect
    << "in enhanced font 'DejaVu Sans,11' linewidth 1.5\n"
    << "set output '" << f.name << ".pdf'\n"
    << f.body << "\nunset output\n";
  return s.str();
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

}  // namespace

std::string data_block(const std::string& name, const std::string& rows) {
  std::string out = "$";
  out += name;
  out += " << EOD\n";
  out += rows;
  if (!rows.empty() && rows.back() != '\n') out += '\n';
  out += "EOD\n";
  return out;
}

std::string gnuplot_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  out += '"';
  return out;
}

void require_gnuplot() {
  if (!on_path("gnuplot")) {
    throw InputError(
        "gnuplot not found on PATH: the report draws its figures with it (Debian: apt-get "
        "install gnuplot-nox, or run scripts/setup)");
  }
}

void render_figures(const std::vector<GnuplotFigure>& figures, const fs::path& dir) {
  require_gnuplot();
  std::string script = "# The report's figures: gnuplot figures.gp redraws them.\n";
  for (const auto& f : figures) script += f.data;
  for (const auto& f : figures) script += terminals_and_body(f);
  write_file_atomically(dir / "figures.gp", script);

  const fs::path log = dir / "gnuplot.log";
  const pid_t pid = ::fork();
  if (pid < 0) throw OutputError("cannot start gnuplot (fork failed)");
  if (pid == 0) {
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    if (out < 0 || in < 0 || ::chdir(dir.c_str()) != 0) ::_exit(126);
    ::dup2(in, STDIN_FILENO);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(out, STDERR_FILENO);
    ::execlp("gnuplot", "gnuplot", "figures.gp", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::string printed;
  try {
    printed = read_text_file(log);
  } catch (const InputError&) {
  }
  fs::remove(log);
  // Its warnings (an empty range, say) leave a figure drawn; only a failed script is an error.
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string why = "gnuplot failed drawing the figures in ";
    why += (dir / "figures.gp").string();
    why += ": ";
    if (printed.empty()) {
      why += "exit status ";
      why += std::to_string(WEXITSTATUS(status));
    } else {
      why += printed;
    }
    throw OutputError(why);
  }
  for (const auto& f : figures) {
    for (const char* ext : {".svg", ".pdf"}) {
      const fs::path file = dir / (f.name + ext);
      if (!fs::exists(file) || fs::file_size(file) == 0) {
        throw OutputError(file.string() + ": gnuplot wrote no figure");
      }
    }
  }
}

}  // namespace chaserig::experiments
