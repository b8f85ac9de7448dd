#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

namespace skillforge::bench {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::ofstream openForWriting(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write (is the folder writable?)");
  return out;
}

std::string number(double v) { return fmt::format("{:.3g}", v); }

std::size_t indexOf(const std::vector<Contestant>& contestants, const std::string& name) {
  for (std::size_t i = 0; i < contestants.size(); ++i)
    if (contestants[i].name == name) return i;
  return contestants.size();
}

}  // namespace

std::vector<std::vector<double>> BenchmarkReport::medians() const {
  std::vector<std::vector<std::vector<double>>> values(cells.size(), std::vector<std::vector<double>>(contestants.size()));
  for (const auto& r : runs) values[r.cell][r.contestant].push_back(r.value);
  std::vector<std::vector<double>> out(cells.size(), std::vector<double>(contestants.size()));
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (std::size_t a = 0; a < contestants.size(); ++a) out[c][a] = median(values[c][a]);
  return out;
}

std::vector<std::string> BenchmarkReport::targetMisses() const {
  const auto m = medians();
  std::vector<std::string> misses;
  // Every SkillForge optimizer at its defaults below uniform random search, in every cell.
  const std::size_t random = indexOf(contestants, "sf:random");
  for (std::size_t c = 0; c < cells.size() && random < contestants.size(); ++c)
    for (std::size_t a = 0; a < contestants.size(); ++a)
      if (a != random && contestants[a].library == "SkillForge" && !(m[c][a] < m[c][random]))
        misses.push_back(fmt::format("{}: {} {} does not beat sf:random {}", cells[c].label(), contestants[a].name,
                                     number(m[c][a]), number(m[c][random])));
  // cmaes at or below pagmo2's CMA-ES in at least 7 of the 8 columns of every table.
  const std::size_t ours = indexOf(contestants, "sf:cmaes"), theirs = indexOf(contestants, "pagmo:cmaes");
  if (ours < contestants.size() && theirs < contestants.size())
    for (bool noisy : {false, true})
      for (bool rotated : {false, true}) {
        std::size_t columns = 0, at_or_below = 0;
        std::string lost;
        for (std::size_t c = 0; c < cells.size(); ++c) {
          if (cells[c].noisy != noisy || cells[c].rotated != rotated) continue;
          ++columns;
          if (m[c][ours] <= m[c][theirs]) ++at_or_below;
          else lost += fmt::format(" {} ({} > {})", cells[c].label(), number(m[c][ours]), number(m[c][theirs]));
        }
        if (columns > 0 && at_or_below + 1 < columns)
          misses.push_back(fmt::format("sf:cmaes at or below pagmo:cmaes in {} of {} {}{} columns, not {}:{}",
                                       at_or_below, columns, rotated ? "rotated" : "shifted",
                                       noisy ? " noisy" : " noise-free", columns - 1, lost));
      }
  // tabu is not hcr: some run differs.
  const std::size_t tabu = indexOf(contestants, "sf:tabu"), hcr = indexOf(contestants, "sf:hcr");
  if (tabu < contestants.size() && hcr < contestants.size()) {
    std::vector<double> a, b;
    for (const auto& r : runs) {
      if (r.contestant == tabu) a.push_back(r.value);
      if (r.contestant == hcr) b.push_back(r.value);
    }
    if (a == b) misses.push_back("sf:tabu's runs are sf:hcr's, value for value");
  }
  return misses;
}

void BenchmarkReport::writeCsv(const std::filesystem::path& file) const {
  auto out = openForWriting(file);
  out << "cell,function,dimension,rotated,noisy,seed,algorithm,f_at_best,evaluations\n";
  for (const auto& r : runs) {
    const Cell& cell = cells[r.cell];
    out << cell.label() << ',' << cell.function << ',' << cell.dimension << ',' << cell.rotated << ',' << cell.noisy
        << ',' << r.seed << ',' << contestants[r.contestant].name << ',' << fmt::format("{:.17g}", r.value) << ','
        << r.evaluations << '\n';
  }
}

void BenchmarkReport::writeMarkdown(const std::filesystem::path& file) const {
  const auto m = medians();
  auto out = openForWriting(file);
  out << fmt::format("Median over {} seeds of the noise-free f at the best observed point, {} evaluations per run "
                     "(lower is better; bold: best in the column). {}; {:.0f} s wall.\n\n",
                     seeds, budget, machine, wall_s);
  // One table per (rotated, noisy): rows are algorithms, columns function x dimension.
  for (bool noisy : {false, true})
    for (bool rotated : {false, true}) {
      std::vector<std::size_t> columns;
      for (std::size_t c = 0; c < cells.size(); ++c)
        if (cells[c].rotated == rotated && cells[c].noisy == noisy) columns.push_back(c);
      if (columns.empty()) continue;
      out << "#### " << (rotated ? "Shifted and rotated" : "Shifted") << (noisy ? ", noisy" : ", noise-free") << "\n\n";
      out << "| algorithm |";
      for (std::size_t c : columns) out << ' ' << cells[c].function << ' ' << cells[c].dimension << "D |";
      out << "\n|---|";
      for (std::size_t i = 0; i < columns.size(); ++i) out << "---:|";
      out << '\n';
      for (std::size_t a = 0; a < contestants.size(); ++a) {
        out << "| " << contestants[a].name << " |";
        for (std::size_t c : columns) {
          const double best = *std::min_element(m[c].begin(), m[c].end());
          const std::string v = number(m[c][a]);
          out << ' ' << (m[c][a] == best ? "**" + v + "**" : v) << " |";
        }
        out << '\n';
      }
      out << '\n';
    }
  const auto misses = targetMisses();
  out << "#### Targets\n\n";
  out << "Every SkillForge optimizer at its defaults has a lower median than uniform random search (`sf:random`) "
         "in every cell; SkillForge's `cmaes` is at or below pagmo2's `cmaes` median in at least 7 of the 8 columns "
         "of every table; `tabu` and `hcr` differ.\n\n";
  if (misses.empty()) out << "All met.\n";
  for (const auto& miss : misses) out << "- missed: " << miss << '\n';
  out << "\n#### Settings\n\n| algorithm | library | settings |\n|---|---|---|\n";
  for (const auto& c : contestants) out << "| " << c.name << " | " << c.library << " | " << c.settings << " |\n";
}

void BenchmarkReport::writeSvg(const std::filesystem::path& file) const {
  // A rank chart: one column per cell, one row per algorithm, coloured by the algorithm's rank in
  // the cell (green best, red worst); the median is in each square's tooltip.
  const auto m = medians();
  const int cell_w = 22, row_h = 20, left = 110, top = 150, n_rows = static_cast<int>(contestants.size()),
            n_cols = static_cast<int>(cells.size());
  const int width = left + n_cols * cell_w + 90, height = top + n_rows * row_h + 40;
  auto out = openForWriting(file);
  out << fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" "
                     "font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
                     width, height);
  out << fmt::format("<text x=\"{}\" y=\"16\" font-size=\"13\">Rank of each algorithm's median per cell ({} seeds, {} "
                     "evaluations; green = best)</text>\n",
                     left, seeds, budget);
  for (int c = 0; c < n_cols; ++c) {
    const int x = left + c * cell_w + cell_w / 2;
    out << fmt::format("<text transform=\"translate({},{}) rotate(-60)\">{}</text>\n", x + 4, top - 6,
                       cells[static_cast<std::size_t>(c)].label());
  }
  for (int a = 0; a < n_rows; ++a)
    out << fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", left - 6, top + a * row_h + 14,
                       contestants[static_cast<std::size_t>(a)].name);
  for (int c = 0; c < n_cols; ++c) {
    const auto& row = m[static_cast<std::size_t>(c)];
    for (int a = 0; a < n_rows; ++a) {
      const double v = row[static_cast<std::size_t>(a)];
      const double rank = static_cast<double>(std::count_if(row.begin(), row.end(), [&](double o) { return o < v; }));
      const double t = n_rows > 1 ? rank / (n_rows - 1) : 0;  // 0 best, 1 worst
      const int red = static_cast<int>(std::lround(60 + 180 * t)), green = static_cast<int>(std::lround(200 - 150 * t));
      out << fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"rgb({},{},80)\" stroke=\"white\">"
                         "<title>{} {}: {}</title></rect>\n",
                         left + c * cell_w, top + a * row_h, cell_w, row_h, red, green,
                         contestants[static_cast<std::size_t>(a)].name, cells[static_cast<std::size_t>(c)].label(),
                         number(v));
      out << fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"9\" fill=\"white\">{}</text>\n",
                         left + c * cell_w + cell_w / 2, top + a * row_h + 14, static_cast<int>(rank) + 1);
    }
  }
  out << "</svg>\n";
}

}  // namespace skillforge::bench
