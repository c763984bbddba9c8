#include "plots.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "servotree/eval/rows.hpp"
#include "text.hpp"

namespace servotree::eval {

namespace fs = std::filesystem;

std::string writePlots(const fs::path& dir, const nlohmann::json& summary) {
  const fs::path data = dir / "plots";
  fs::create_directories(data);
  std::ofstream success(data / "success.dat"), failures(data / "failures.dat"), servo(data / "servo_steps.dat");
  success << "# variant first first_low first_high all all_low all_high (percent)\n";
  // Header lines without '#': they name the columns for gnuplot's columnhead().
  failures << "variant";
  for (const std::string& c : kCauses) failures << " " << c;
  failures << "\n";
  servo << "step";
  for (const nlohmann::json& v : summary["variants"]) servo << " " << v["name"].get<std::string>();
  servo << "\n";
  std::size_t longest = 0;
  for (const nlohmann::json& v : summary["variants"]) {
    const nlohmann::json &f = v["first_block"], &a = v["all_blocks"];
    success << v["name"].get<std::string>();
    for (const nlohmann::json* r : {&f, &a})
      success << " " << 100.0 * (*r)["rate"].get<double>() << " " << 100.0 * (*r)["wilson95_low"].get<double>() << " "
              << 100.0 * (*r)["wilson95_high"].get<double>();
    success << "\n";
    failures << v["name"].get<std::string>();
    for (const std::string& cause : kCauses) failures << " " << v["causes"][cause];
    failures << "\n";
    longest = std::max(longest, v["servo_steps_by_step"].size());
  }
  for (std::size_t i = 0; i < longest; ++i) {
    servo << i + 1;
    for (const nlohmann::json& v : summary["variants"])
      servo << " " << (i < v["servo_steps_by_step"].size() ? fixed(v["servo_steps_by_step"][i]["mean"], 2) : "NaN");
    servo << "\n";
  }
  success.close();
  failures.close();
  servo.close();
  const std::size_t variants = summary["variants"].size();
  std::ofstream gp(data / "plots.gp");
  gp << "# Drawn by servotree eval; rerun with: gnuplot plots/plots.gp (in the evaluation folder)\n"
     << "set terminal pngcairo size 800,480 font 'sans,11'\n"
     << "set termoption noenhanced\nset datafile missing 'NaN'\nset key outside right top\nset grid ytics\n"
     << "set xtics rotate by -25 offset -1,0\n"  // variant names side by side would overlap
     << "set output 'success.png'\nset title 'Success per variant (95 % Wilson interval)'\n"
     << "set ylabel 'success (%)'\nset yrange [0:105]\nset style data histogram\n"
     << "set style histogram errorbars gap 2 lw 1.5\nset style fill solid 0.7 border -1\nset boxwidth 0.9\n"
     << "plot 'plots/success.dat' using 2:3:4:xtic(1) title 'first block', '' using 5:6:7 title 'all blocks'\n"
     << "set output 'failures.png'\nset title 'Failure causes per variant'\nset ylabel 'failed steps'\n"
     << "set yrange [0:*]\nset style histogram rowstacked\nset boxwidth 0.6\n"
     << "plot for [c=2:" << kCauses.size() + 1 << "] 'plots/failures.dat' using c:xtic(1) title columnhead(c)\n"
     << "set output 'servo_steps.png'\nset title 'Mean servo steps per step index'\nset style data linespoints\n"
     << "set xtics norotate offset 0,0\nset xlabel 'step'\nset ylabel 'servo steps'\nset xtics 1\nset yrange [0:*]\n"
     << "plot for [c=2:" << variants + 1 << "] 'plots/servo_steps.dat' using 1:c title columnhead(c) lw 2 pt 7\n";
  gp.close();
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    return "gnuplot not found: no plots drawn (install Debian's gnuplot-nox, then run gnuplot plots/plots.gp in " +
           dir.string() + ")";
  const std::string command = "cd '" + dir.string() + "' && gnuplot plots/plots.gp > plots/gnuplot.log 2>&1";
  if (std::system(command.c_str()) != 0)
    return "gnuplot failed drawing the plots; see " + (data / "gnuplot.log").string();
  return "";
}

}  // namespace servotree::eval
