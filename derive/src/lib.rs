//! kanegen-derive: the declaration language (proc-macros) for frames, bodies,
//! coordinates, prescribed motions and constraints.
