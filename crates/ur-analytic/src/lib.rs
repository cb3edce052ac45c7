//! Closed-form inverse kinematics of Universal Robots arms. (Filled by the `ur-analytic` issue.)
