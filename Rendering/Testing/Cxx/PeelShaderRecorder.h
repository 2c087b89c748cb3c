// Test helper: the fragment shader a ray caster draws with, and its active
// text (what the GLSL preprocessor keeps), for tests that prove a scene's
// shader holds only the code the scene uses.
#ifndef PeelShaderRecorder_h
#define PeelShaderRecorder_h

#include "vtkCallbackCommand.h"
#include "vtkNew.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace peeltest
{
/**
 * Records the fragment shader a mapper draws with: observe the mapper's
 * UpdateShaderEvent with Command (it fires on every render, also those that
 * reuse the shader, with the program as call data).
 */
struct ShaderRecorder
{
  std::string Source;
  vtkNew<vtkCallbackCommand> Command;
  ShaderRecorder()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long, void* self, void* data)
      {
        auto* program = static_cast<vtkShaderProgram*>(data);
        static_cast<ShaderRecorder*>(self)->Source = program->GetFragmentShader()->GetSource();
      });
  }
};

namespace detail
{
/// Evaluates "defined(A) || defined(B)", "defined(A) && defined(B)" or
/// "NAME op N" (op one of == != < > <= >=, NAME defined as a number in
/// values): 1 true, 0 false, -1 not understood.
inline int EvaluateCondition(const std::string& expression, const std::set<std::string>& defines,
  const std::map<std::string, long>& values = {})
{
  std::istringstream comparison(expression);
  std::string name, op;
  long number = 0;
  if (comparison >> name >> op >> number && values.count(name) > 0)
  {
    const long v = values.at(name);
    const int result = op == "==" ? v == number
      : op == "!="                ? v != number
      : op == "<"                 ? v < number
      : op == ">"                 ? v > number
      : op == "<="                ? v <= number
      : op == ">="                ? v >= number
                                  : -1;
    return result;
  }
  std::istringstream tokens(expression);
  std::string token;
  bool any = false, all = true, sawOr = false, sawAnd = false, understood = true;
  while (tokens >> token)
  {
    if (token == "||")
    {
      sawOr = true;
    }
    else if (token == "&&")
    {
      sawAnd = true;
    }
    else if (token.rfind("defined(", 0) == 0 && token.back() == ')')
    {
      const bool value = defines.count(token.substr(8, token.size() - 9)) > 0;
      any = any || value;
      all = all && value;
    }
    else
    {
      understood = false;
    }
  }
  if (!understood || (sawOr && sawAnd) || (!sawOr && !sawAnd && !any && all))
  {
    return -1; // also an empty condition
  }
  return (sawOr ? any : all) ? 1 : 0;
}
}

/// The source without its comments (// to the end of the line, /* */).
inline std::string StripComments(const std::string& source)
{
  std::string out;
  for (size_t i = 0; i < source.size();)
  {
    if (source.compare(i, 2, "//") == 0)
    {
      i = source.find('\n', i);
      i = i == std::string::npos ? source.size() : i;
    }
    else if (source.compare(i, 2, "/*") == 0)
    {
      i = source.find("*/", i + 2);
      i = i == std::string::npos ? source.size() : i + 2;
    }
    else
    {
      out += source[i++];
    }
  }
  return out;
}

/**
 * The code of a GLSL source that its preprocessor keeps, without comments,
 * given the #define lines it meets: #ifdef, #ifndef, #if defined(...) with
 * || or &&, #else and #endif. Conditions it does not understand keep both
 * branches.
 */
inline std::string ActiveText(const std::string& commented)
{
  const std::string source = StripComments(commented);
  std::set<std::string> defines;
  std::map<std::string, long> values;
  struct Level
  {
    bool Active;  // this branch is kept
    bool Taken;   // an earlier branch of this #if was kept
    bool Unknown; // condition not understood: keep all branches
  };
  std::vector<Level> stack;
  auto active = [&]()
  {
    for (const Level& l : stack)
    {
      if (!l.Active)
      {
        return false;
      }
    }
    return true;
  };
  std::istringstream lines(source);
  std::string line, kept;
  while (std::getline(lines, line))
  {
    const size_t first = line.find_first_not_of(" \t");
    const std::string trimmed = first == std::string::npos ? "" : line.substr(first);
    std::istringstream words(trimmed);
    std::string directive, name;
    words >> directive;
    if (directive == "#ifdef" || directive == "#ifndef")
    {
      words >> name;
      const bool value = (defines.count(name) > 0) == (directive == "#ifdef");
      stack.push_back({ value, value, false });
    }
    else if (directive == "#if")
    {
      std::string rest;
      std::getline(words, rest);
      const int value = detail::EvaluateCondition(rest, defines, values);
      stack.push_back({ value != 0, value == 1, value < 0 });
    }
    else if (directive == "#else" && !stack.empty())
    {
      Level& l = stack.back();
      l.Active = l.Unknown || !l.Taken;
    }
    else if (directive == "#endif" && !stack.empty())
    {
      stack.pop_back();
    }
    else if (active())
    {
      if (directive == "#define" && (words >> name))
      {
        defines.insert(name);
        long number;
        if (words >> number)
        {
          values[name] = number;
        }
      }
      kept += line + "\n";
    }
  }
  return kept;
}
}

#endif
