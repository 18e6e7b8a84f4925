// A plugin that registers nothing (a valid manifest, no registrar).
namespace numels::test {
int nothingRegistered() { return 0; }
}  // namespace numels::test
