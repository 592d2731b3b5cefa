#include "Application.h"

int main(int argc, char** argv) {
  return qv::runQuatview(argc, argv);
}
