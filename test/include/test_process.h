// Running a program of the project from a test: its exit status and its output.
#ifndef CGAL_BOF_TEST_PROCESS_H
#define CGAL_BOF_TEST_PROCESS_H

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace bof_test {

// `s` quoted for /bin/sh.
inline std::string shell_quote(const std::string& s)
{
  std::string out = "'";
  for(char c : s)
  {
    if(c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

struct Run_result
{
  bool exited = false; // false: killed by a signal (a crash)
  int code = -1;       // exit code, or the signal number when !exited
  std::string output;  // stdout and stderr
};

// Runs `exe arguments` (arguments already quoted) and collects stdout and stderr.
inline Run_result run_program(const std::string& exe, const std::string& arguments, bool with_stderr = true)
{
  Run_result r;
  const std::string command = shell_quote(exe) + " " + arguments + (with_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* p = popen(command.c_str(), "r");
  if(p == nullptr)
  {
    r.output = "popen failed";
    return r;
  }
  std::array<char, 4096> buffer;
  std::size_t n;
  while((n = std::fread(buffer.data(), 1, buffer.size(), p)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(p);
  r.exited = WIFEXITED(status);
  r.code = r.exited ? WEXITSTATUS(status) : (WIFSIGNALED(status) ? WTERMSIG(status) : -1);
  return r;
}

} // namespace bof_test

#endif // CGAL_BOF_TEST_PROCESS_H
