// Packaging test: compiles against the installed iksph headers and prints the library version.
#include <iostream>

#include <iksph/iksph.hpp>

int main() {
  std::cout << "iksph " << iksph::version_string << '\n';
  return 0;
}
