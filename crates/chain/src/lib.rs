//! Serial kinematic chains built from URDF or DH tables, with dual-quaternion forward
//! kinematics. (Filled by the `chain` issue.)
