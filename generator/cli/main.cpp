// trajgen command line: dispatch to the subcommands.
#include <iostream>
int main() { std::cerr << "trajgen: not built yet\n"; return 2; }
