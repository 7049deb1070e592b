// Placeholder until the OpenSubdiv refiner wrapper lands.
namespace hamstrip::subdiv {}
