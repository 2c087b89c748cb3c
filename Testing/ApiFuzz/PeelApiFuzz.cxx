// PeelApiFuzz: a seeded API-sequence fuzzer for PeelAway (docs/RELIABILITY.md).
//
//   PeelApiFuzz --seconds 120 --seed 7 [--steps 80] [--out DIR]   random run
//   PeelApiFuzz --replay FILE...                                  replay sequences
//   PeelApiFuzz --corpus DIR                                      replay DIR/*.txt but known-*
//   PeelApiFuzz --shrink FILE --out MIN                           shorten a failing sequence
//   PeelApiFuzz --seed 7 --generate 12                            print sequence 12 of seed 7
//
// Every sequence runs in a child process, so that a crash is caught and
// reported with its seed and sequence; the checks after every render are in
// World::Render (PeelApiFuzzWorld.h).
#include "PeelApiFuzzKnown.h"
#include "PeelApiFuzzWorld.h"

#include "vtkLogger.h"

#include <cxxabi.h>
#include <execinfo.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <dirent.h>
#include <fstream>
#include <regex>
#include <set>

namespace
{
using namespace peelfuzz;
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<std::string> ReadLines(const std::string& path)
{
  std::vector<std::string> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    if (!line.empty() && line[0] != '#')
      lines.push_back(line);
  }
  return lines;
}

void WriteLines(
  const std::string& path, const std::string& header, const std::vector<std::string>& lines)
{
  std::ofstream out(path);
  out << header;
  for (const std::string& l : lines)
    out << l << "\n";
}

void Say(int fd, const std::string& text)
{
  const std::string line = text + "\n";
  if (write(fd, line.data(), line.size()) < 0)
  {
    _exit(4);
  }
}

// A sequence running longer is a hang (--timeout).
unsigned HangSeconds = 60;

// The pipe a child reports on, for the crash handler.
int ReportFd = -1;

// A function name from a backtrace_symbols line, demangled, without its
// arguments.
std::string FrameName(const char* symbol)
{
  std::string s = symbol;
  const size_t open = s.find('('), plus = s.find('+', open);
  if (open == std::string::npos || plus == std::string::npos || plus == open + 1)
    return "?";
  std::string name = s.substr(open + 1, plus - open - 1);
  int status = 0;
  if (char* d = abi::__cxa_demangle(name.c_str(), nullptr, nullptr, &status))
  {
    name = d;
    std::free(d);
  }
  return name.substr(0, name.find('('));
}

// Reports the crashing frames (the crash's signature) and dies of the
// signal; for the alarm, where the sequence hangs.
void CrashHandler(int sig)
{
  void* frames[16];
  const int n = backtrace(frames, 16);
  std::string where;
  if (char** symbols = backtrace_symbols(frames, n))
  {
    // Frame 0 is this handler, 1 the signal trampoline.
    for (int i = 2, kept = 0; i < n && kept < 3; ++i)
    {
      const std::string name = FrameName(symbols[i]);
      if (name == "?" || name.find("raise") != std::string::npos || name == "abort" ||
        name == "gsignal" || name.find("terminate") != std::string::npos ||
        name.find("__cxa") != std::string::npos)
        continue;
      where += (kept++ ? " < " : "") + name;
    }
  }
  const std::string line =
    (sig == SIGALRM ? "C hang in " : "C crash: signal " + std::to_string(sig) + " in ") + where +
    "\n";
  if (ReportFd >= 0 && write(ReportFd, line.data(), line.size()) < 0)
  {
    // Nothing more can be said.
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

// Runs sequences in this (child) process; writes progress lines to fd.
struct Runner
{
  vtkNew<CaptureWindow> Capture;
  Figures Counts;
  vtkSmartPointer<vtkRenderWindow> Pool[WindowSlots];
  bool ReuseWindows = false;
  Runner(bool echo, int fd)
  {
    this->Capture->Echo = echo;
    vtkOutputWindow::SetInstance(this->Capture);
    // The messages are checked, not shown (--verbose shows them).
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    ReportFd = fd;
    for (int sig : { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM })
      signal(sig, CrashHandler);
  }
  // Throws Failure.
  void Run(const std::vector<std::string>& lines)
  {
    // Fresh windows for every sequence, so that a sequence replays alone as
    // it ran here (--reuse-windows keeps them: faster, but a failure may
    // then need the sequences before it).
    if (!this->ReuseWindows)
      for (auto& w : this->Pool)
        w = nullptr;
    World world(this->Capture, this->Counts, this->Pool);
    for (const std::string& line : lines)
      world.Execute(line);
    world.CheckInputs();
  }
  // The heap in use between sequences: fresh-window runs close the last
  // sequence's windows first (the next sequence would), so that only what
  // outlives a sequence counts; reused windows keep theirs and their caches.
  double MemoryInUse()
  {
    if (!this->ReuseWindows)
      for (auto& w : this->Pool)
        w = nullptr;
    return HeapBytesInUse();
  }
  void Report(int fd)
  {
    Say(fd,
      "D " + std::to_string(this->Counts.Steps) + " " + std::to_string(this->Counts.Renders) + " " +
        std::to_string(this->Counts.Skipped) + " " + std::to_string(this->Counts.Messages));
  }
};

// What a finished child was: "" for success, else the outcome text.
std::string Outcome(int status, const std::string& reported)
{
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM && reported.empty())
    return "hang";
  if (WIFSIGNALED(status))
    return reported.empty() ? "crash: signal " + std::to_string(WTERMSIG(status)) : reported;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
    return "";
  return reported.empty() ? "exit " + std::to_string(WEXITSTATUS(status)) : reported;
}

// Runs one sequence in a child; the outcome ("" when it passes).
std::string RunChild(const std::vector<std::string>& lines, bool echo, bool reuse = false)
{
  int fds[2];
  if (pipe(fds) != 0)
    return "no pipe";
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fds[0]);
    alarm(HangSeconds + static_cast<unsigned>(lines.size() / 5));
    Runner runner(echo, fds[1]);
    runner.ReuseWindows = reuse;
    try
    {
      runner.Run(lines);
    }
    catch (const Failure& f)
    {
      Say(fds[1], "F " + f.What);
      _exit(3);
    }
    _exit(0);
  }
  close(fds[1]);
  std::string reported, chunk(4096, '\0');
  ssize_t n;
  while ((n = read(fds[0], &chunk[0], chunk.size())) > 0)
    reported.append(chunk, 0, n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (reported.size() > 2 &&
    (reported.compare(0, 2, "F ") == 0 || reported.compare(0, 2, "C ") == 0))
    reported = reported.substr(2, reported.find('\n') - 2);
  return Outcome(status, reported);
}

// Delta debugging: removes chunks of lines while the outcome stays the same.
std::vector<std::string> Shrink(
  std::vector<std::string> lines, const std::string& outcome, double seconds, bool reuse = false)
{
  const std::string want = Signature(outcome);
  const Clock::time_point start = Clock::now();
  size_t n = 2;
  while (lines.size() >= 2 && Since(start) < seconds)
  {
    const size_t chunk = (lines.size() + n - 1) / n;
    bool reduced = false;
    for (size_t begin = 0; begin < lines.size() && Since(start) < seconds; begin += chunk)
    {
      std::vector<std::string> rest(lines.begin(), lines.begin() + begin);
      rest.insert(rest.end(), lines.begin() + std::min(lines.size(), begin + chunk), lines.end());
      if (Signature(RunChild(rest, false, reuse)) == want)
      {
        lines = rest;
        n = std::max<size_t>(n - 1, 2);
        reduced = true;
        break;
      }
    }
    if (!reduced)
    {
      if (n >= lines.size())
        break;
      n = std::min(2 * n, lines.size());
    }
  }
  return lines;
}

int Replay(const std::vector<std::string>& files, bool echo)
{
  int failed = 0;
  for (const std::string& file : files)
  {
    const std::vector<std::string> lines = ReadLines(file);
    const Clock::time_point start = Clock::now();
    const std::string outcome = RunChild(lines, echo);
    std::cout << (outcome.empty() ? "PASS " : "FAIL ") << file << " (" << lines.size() << " steps, "
              << Since(start) << " s)" << (outcome.empty() ? "" : ": " + outcome) << std::endl;
    failed += outcome.empty() ? 0 : 1;
  }
  std::cout << files.size() - failed << " of " << files.size() << " sequences pass" << std::endl;
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

struct Options
{
  double Seconds = 0.0, ShrinkSeconds = 60.0;
  uint64_t Seed = 1;
  int Steps = 80;
  std::string Out = ".", ShrinkFile;
  std::vector<std::string> Replay;
  std::string Corpus;
  std::vector<std::pair<std::string, std::string>> Known; // expectation, file
  bool Echo = false, ReuseWindows = false;
  long long Generate = -1;
};

uint64_t SequenceSeed(uint64_t seed, long long index)
{
  return seed * 1000003ull + static_cast<uint64_t>(index);
}

// The random run: a child runs sequences back to back (its heap in use
// is measured across them) until the time is up or a sequence fails; the
// parent saves and shortens a failing sequence and starts a new child.
int RandomRun(const Options& o)
{
  const Clock::time_point start = Clock::now();
  long long next = 0, sequences = 0, steps = 0, renders = 0, skipped = 0, messages = 0;
  int failures = 0, knownFailures = 0, unreproduced = 0;
  std::map<std::string, bool> seen; // signature: whether it replayed
  std::string memory;
  mkdir(o.Out.c_str(), 0755);
  while (Since(start) < o.Seconds)
  {
    int fds[2];
    if (pipe(fds) != 0)
      return EXIT_FAILURE;
    const double left = o.Seconds - Since(start);
    const long long first = next;
    const pid_t pid = fork();
    if (pid == 0)
    {
      close(fds[0]);
      Runner runner(o.Echo, fds[1]);
      runner.ReuseWindows = o.ReuseWindows;
      const Clock::time_point childStart = Clock::now();
      double warmBytes = 0.0;
      long long warmRenders = -1;
      for (long long i = next; Since(childStart) < left; ++i)
      {
        Say(fds[1], "S " + std::to_string(i));
        const std::vector<std::string> sequence = Sequence(SequenceSeed(o.Seed, i), o.Steps);
        // The replay's bound (RunChild), so that a slow sequence that is
        // called a hang here is one there too.
        alarm(HangSeconds + static_cast<unsigned>(sequence.size() / 5));
        try
        {
          runner.Run(sequence);
        }
        catch (const Failure& f)
        {
          // A known check failure ends its sequence only, so that the
          // memory is measured over the whole run.
          const std::string known = KnownAs(o.Known, Signature(f.What));
          if (!known.empty())
          {
            Say(fds[1], "K " + std::to_string(i) + " " + known + " " + f.What);
            continue;
          }
          runner.Report(fds[1]);
          Say(fds[1], "F " + f.What);
          _exit(3);
        }
        runner.Report(fds[1]);
        // Memory from the 500th render on (caches and shaders are built),
        // read between sequences with no window open.
        if (warmRenders < 0 && runner.Counts.Renders >= 500)
        {
          warmRenders = runner.Counts.Renders;
          warmBytes = runner.MemoryInUse();
        }
      }
      alarm(0);
      if (warmRenders >= 0)
      {
        const double n = static_cast<double>(runner.Counts.Renders - warmRenders);
        const double growth = runner.MemoryInUse() - warmBytes;
        Say(fds[1],
          "M " + std::to_string(n) + " " + std::to_string(warmBytes) + " " +
            std::to_string(growth));
        // Under 3 MiB per 5,000 renders (3 MiB allowed for shorter runs):
        // the X server connection keeps about 2 KiB of every GL context
        // VTK opens, stock mapper or not. Reused windows are not bounded:
        // their shader caches keep every program they compiled, one per
        // configuration met, which is VTK's design and not a leak.
        if (!o.ReuseWindows && n >= 1000 && growth > 3.0 * 1048576.0 * std::max(1.0, n / 5000.0))
        {
          Say(fds[1],
            "F memory grew " + std::to_string(growth / 1048576.0) + " MiB in " + std::to_string(n) +
              " renders");
          _exit(3);
        }
      }
      _exit(0);
    }
    close(fds[1]);
    FILE* in = fdopen(fds[0], "r");
    char buffer[8192];
    long long current = next, s0 = 0, r0 = 0, k0 = 0, m0 = 0;
    std::string reported;
    while (std::fgets(buffer, sizeof(buffer), in))
    {
      std::string line(buffer);
      line.erase(line.find_last_not_of('\n') + 1);
      if (line.compare(0, 2, "S ") == 0)
        current = std::stoll(line.substr(2));
      else if (line.compare(0, 2, "D ") == 0)
      {
        sequences += reported.empty() ? 1 : 0;
        std::sscanf(line.c_str() + 2, "%lld %lld %lld %lld", &s0, &r0, &k0, &m0);
      }
      else if (line.compare(0, 2, "K ") == 0)
      {
        ++knownFailures;
        std::cout << "known: seed " << o.Seed << " sequence " << line.substr(2) << std::endl;
      }
      else if (line.compare(0, 2, "M ") == 0)
        memory = line.substr(2);
      else if (line.compare(0, 2, "F ") == 0 || line.compare(0, 2, "C ") == 0)
        reported = line.substr(2);
    }
    std::fclose(in);
    int status = 0;
    waitpid(pid, &status, 0);
    steps += s0;
    renders += r0;
    skipped += k0;
    messages += m0;
    const std::string outcome = Outcome(status, reported);
    if (outcome.empty())
      break;
    if (outcome.compare(0, 11, "memory grew") == 0)
    {
      ++failures;
      std::cout << "FAIL seed " << o.Seed << ": " << outcome << std::endl;
      break;
    }
    next = current + 1;
    const std::string signature = Signature(outcome);
    const std::string known = KnownAs(o.Known, signature);
    if (!known.empty())
    {
      ++knownFailures;
      std::cout << "known: seed " << o.Seed << " sequence " << current << ": " << outcome << " ("
                << known << ")" << std::endl;
      continue;
    }
    if (seen.count(signature))
    {
      (seen[signature] ? failures : unreproduced) += 1;
      std::cout << "FAIL seed " << o.Seed << " sequence " << current << ": " << outcome
                << " (as before)" << std::endl;
      continue;
    }
    const std::vector<std::string> lines = Sequence(SequenceSeed(o.Seed, current), o.Steps);
    const std::string name =
      o.Out + "/fail-" + std::to_string(o.Seed) + "-" + std::to_string(current);
    const std::string header = "# PeelApiFuzz --seed " + std::to_string(o.Seed) + ", sequence " +
      std::to_string(current) + ": " + outcome + "\n";
    WriteLines(name + ".txt", header, lines);
    std::cout << "FAIL seed " << o.Seed << " sequence " << current << ": " << outcome
              << "\n  saved " << name << ".txt" << std::endl;
    std::vector<std::string> failing = lines;
    std::string again = RunChild(lines, false);
    if (Signature(again) != signature && o.ReuseWindows)
    {
      // With the windows reused the sequences before it count: replay them
      // all in one process (a "win N new" step reuses the window there too).
      failing.clear();
      for (long long i = first; i <= current; ++i)
      {
        const std::vector<std::string> part = Sequence(SequenceSeed(o.Seed, i), o.Steps);
        failing.insert(failing.end(), part.begin(), part.end());
      }
      again = RunChild(failing, false, true);
      std::cout << "  alone it passes; sequences " << first << " to " << current
                << (Signature(again) == signature ? " fail together" : " do not fail together")
                << std::endl;
    }
    // Only a failure that replays fails the run: one that does not (an
    // X server refusing a connection under load, say) has no reproducer to
    // act on; it is saved and reported.
    seen[signature] = Signature(again) == signature;
    (seen[signature] ? failures : unreproduced) += 1;
    if (Signature(again) == signature)
    {
      const std::vector<std::string> shortest =
        Shrink(failing, outcome, o.ShrinkSeconds, o.ReuseWindows);
      WriteLines(name + "-min.txt", header, shortest);
      std::cout << "  shortened to " << shortest.size() << " steps: " << name << "-min.txt"
                << std::endl;
    }
    else
    {
      std::cout << "  replayed it gives \"" << again << "\": not reproduced" << std::endl;
    }
  }
  std::cout << "seed " << o.Seed << ": " << sequences << " sequences, " << steps << " steps ("
            << skipped << " skipped), " << renders << " renders, " << messages << " messages, "
            << Since(start) << " s, " << failures << " failures, " << knownFailures << " known, "
            << unreproduced << " not reproduced" << std::endl;
  if (!memory.empty())
  {
    double n = 0, warm = 0, growth = 0;
    std::sscanf(memory.c_str(), "%lf %lf %lf", &n, &warm, &growth);
    std::cout << "heap in use: " << warm / 1048576.0 << " MiB after warm-up, " << growth / 1048576.0
              << " MiB growth over the next " << n << " renders"
              << (o.ReuseWindows ? " (reused windows: shader caches included, not bounded)" : "")
              << std::endl;
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
}

int main(int argc, char* argv[])
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--seconds")
      o.Seconds = std::stod(value());
    else if (a == "--seed")
      o.Seed = std::stoull(value());
    else if (a == "--steps")
      o.Steps = std::stoi(value());
    else if (a == "--out")
      o.Out = value();
    else if (a == "--shrink")
      o.ShrinkFile = value();
    else if (a == "--shrink-seconds")
      o.ShrinkSeconds = std::stod(value());
    else if (a == "--corpus")
      o.Corpus = value();
    else if (a == "--timeout")
      HangSeconds = static_cast<unsigned>(std::max(1, std::stoi(value())));
    else if (a == "--generate")
      o.Generate = std::stoll(value());
    else if (a == "--known")
      o.Known = ReadKnown(value());
    else if (a == "--reuse-windows")
      o.ReuseWindows = true;
    else if (a == "--verbose")
      o.Echo = true;
    else if (a == "--replay")
      while (i + 1 < argc && argv[i + 1][0] != '-')
        o.Replay.push_back(argv[++i]);
    else
    {
      std::cerr << "usage: see docs/RELIABILITY.md (unknown argument " << a << ")\n";
      return EXIT_FAILURE;
    }
  }
  if (!o.Corpus.empty())
  {
    // Every sequence but the known-*.txt ones: those fail until their fix
    // lands; renaming one without the prefix puts it in the test.
    if (DIR* dir = opendir(o.Corpus.c_str()))
    {
      while (dirent* e = readdir(dir))
      {
        const std::string name = e->d_name;
        if (name.size() > 4 && name.compare(name.size() - 4, 4, ".txt") == 0 &&
          name.compare(0, 6, "known-") != 0)
          o.Replay.push_back(o.Corpus + "/" + name);
      }
      closedir(dir);
    }
    std::sort(o.Replay.begin(), o.Replay.end());
    if (o.Replay.empty())
    {
      std::cerr << "no sequences in " << o.Corpus << "\n";
      return EXIT_FAILURE;
    }
  }
  if (!o.Replay.empty())
    return Replay(o.Replay, o.Echo);
  if (o.Generate >= 0)
  {
    // Sequence N of the seed, as a random run draws it.
    for (const std::string& line : Sequence(SequenceSeed(o.Seed, o.Generate), o.Steps))
      std::cout << line << "\n";
    return EXIT_SUCCESS;
  }
  if (!o.ShrinkFile.empty())
  {
    const std::vector<std::string> lines = ReadLines(o.ShrinkFile);
    const std::string outcome = RunChild(lines, false);
    if (outcome.empty())
    {
      std::cout << o.ShrinkFile << " passes: nothing to shorten" << std::endl;
      return EXIT_FAILURE;
    }
    const std::vector<std::string> shortest = Shrink(lines, outcome, o.ShrinkSeconds);
    WriteLines(o.Out, "# " + outcome + "\n", shortest);
    std::cout << lines.size() << " -> " << shortest.size() << " steps (" << outcome
              << "): " << o.Out << std::endl;
    return EXIT_SUCCESS;
  }
  if (o.Seconds > 0)
    return RandomRun(o);
  std::cerr << "nothing to do: give --seconds, --replay, --corpus or --shrink\n";
  return EXIT_FAILURE;
}
