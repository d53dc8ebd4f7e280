// SPDX-License-Identifier: GPL-2.0-only
#include "lammps_fixture.h"

#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "library.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace membrane_test {

const char *plugin_file()
{
  return MEMBRANE_PLUGIN_FILE;
}

void LammpsTest::open(MPI_Comm comm)
{
  const bool verbose = std::getenv("MEMBRANE_TEST_VERBOSE") != nullptr;
  std::vector<const char *> args = {"membrane_tests", "-log", "none", "-nocite"};
  if (!verbose) {
    args.push_back("-screen");
    args.push_back("none");
  }
  args.push_back(nullptr);
  lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()) - 1, const_cast<char **>(args.data()),
                              comm);
  command(std::string("plugin load ") + plugin_file());
  // LAMMPS only logs a failed plugin load; a test without the plugin must not pass.
  if (count_membrane_plugins() == 0) {
    close();
    throw std::runtime_error(std::string("MEMBRANE plugin did not load from ") + plugin_file());
  }
}

int count_membrane_plugins()
{
  int count = 0;
  char style[64], name[64];
  for (int i = 0; i < lammps_plugin_count(); ++i)
    if (lammps_plugin_name(i, style, name, sizeof(style)) &&
        std::string(name).rfind("membrane/", 0) == 0)
      ++count;
  return count;
}

void LammpsTest::close()
{
  delete lmp;
  lmp = nullptr;
}

void LammpsTest::command(const std::string &line)
{
  lmp->input->one(line);
}

void LammpsTest::commands(const std::string &lines)
{
  std::istringstream in(lines);
  std::string line, pending;
  while (std::getline(in, line)) {
    // honour LAMMPS's '&' continuation
    const auto last = line.find_last_not_of(" \t");
    if (last != std::string::npos && line[last] == '&') {
      pending += line.substr(0, last) + " ";
      continue;
    }
    pending += line;
    if (pending.find_first_not_of(" \t") != std::string::npos) command(pending);
    pending.clear();
  }
  if (!pending.empty()) command(pending);
}

void LammpsTest::run(long nsteps, const std::string &extra)
{
  command("run " + std::to_string(nsteps) + " " + extra);
}

double LammpsTest::thermo(const std::string &keyword)
{
  return lammps_get_thermo(lmp, keyword.c_str());
}

double LammpsTest::equal(const std::string &expression)
{
  command("variable membrane_test_tmp equal \"" + expression + "\"");
  const int ivar = lmp->input->variable->find("membrane_test_tmp");
  return lmp->input->variable->compute_equal(ivar);
}

std::vector<double> LammpsTest::gather(const std::string &name, int count)
{
  std::vector<double> data(static_cast<size_t>(natoms()) * count);
  lammps_gather_atoms(lmp, name.c_str(), 1, count, data.data());
  return data;
}

long LammpsTest::natoms()
{
  return static_cast<long>(lammps_get_natoms(lmp));
}

std::string LammpsTest::error_of(const std::string &lines)
{
  try {
    commands(lines);
  } catch (LAMMPS_NS::LAMMPSAbortException &e) {
    return e.what();
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}

std::string file_text(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

double rel_diff(double a, double b, double floor)
{
  const double scale = std::max({std::fabs(a), std::fabs(b), floor});
  return std::fabs(a - b) / scale;
}

}    // namespace membrane_test
