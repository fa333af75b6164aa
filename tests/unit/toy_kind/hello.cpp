// A plugin of the toy kind: libntrailer_greeter_hello.so.
#include "greeter.hpp"

class Hello final : public toy::Greeter {
 public:
  static constexpr const char* kName = "hello";
  static constexpr const char* kVersion = "0.1.0";
  static constexpr const char* kDescription = "greets in one of two languages (test fixture of a toy plugin kind)";
  static constexpr const char* kCitation = "none";
  static std::vector<ntrailer::ParameterSpec> parameters() {
    using ntrailer::ParameterSpec;
    return {ParameterSpec::text("language", "en", {"en", "fr"}, "language of the greeting"),
            ParameterSpec::integer("repeat", 1, "times the greeting is said").at_least(1).at_most(3)};
  }
  explicit Hello(const ntrailer::ParameterValues& p)
      : word_(p.text("language") == "fr" ? "bonjour" : "hello"), repeat_(p.integer("repeat")) {}
  std::string greet(const std::string& who) const override {
    std::string s;
    for (long i = 0; i < repeat_; ++i) s += word_ + " ";
    return s + who;
  }

 private:
  std::string word_;
  long repeat_;
};

TOY_GREETER(Hello)
