namespace designer {
const char* version() { return "0.1.0"; }
} // namespace designer
