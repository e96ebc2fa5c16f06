// @brief wifixr command line entry point.
#include <cstdio>
int main() { std::puts("wifixr"); return 0; }
