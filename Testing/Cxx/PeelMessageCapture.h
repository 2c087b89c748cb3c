// peeltest::MessageCapture: a vtkOutputWindow that keeps every message VTK
// displays (errors, warnings, text), in order and one line each, from the
// console, so that a test can check what was said and how often.
#ifndef PeelMessageCapture_h
#define PeelMessageCapture_h

#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <iostream>
#include <string>
#include <vector>

namespace peeltest
{
class MessageCapture : public vtkOutputWindow
{
public:
  static MessageCapture* New() { VTK_STANDARD_NEW_BODY(MessageCapture); }
  vtkTypeMacro(MessageCapture, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    std::string message = text ? text : "";
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    {
      message.pop_back();
    }
    for (char& c : message)
    {
      c = c == '\n' ? ' ' : c;
    }
    this->Messages.push_back(message);
    ++this->Total;
    if (this->Echo)
    {
      std::cerr << message << "\n";
    }
  }
  /// How many of the kept messages contain text.
  int Count(const std::string& text) const
  {
    int n = 0;
    for (const std::string& m : this->Messages)
    {
      n += m.find(text) != std::string::npos ? 1 : 0;
    }
    return n;
  }
  std::vector<std::string> Messages;
  long long Total = 0; // every message, also those cleared from Messages
  bool Echo = false;

protected:
  MessageCapture() = default;
  ~MessageCapture() override = default;

private:
  MessageCapture(const MessageCapture&) = delete;
  void operator=(const MessageCapture&) = delete;
};
}

#endif
