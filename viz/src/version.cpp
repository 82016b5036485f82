namespace viz {
const char* version() { return "0.1.0"; }
} // namespace viz
