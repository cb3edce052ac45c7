//! Self-collision and obstacle checks of kinematic chains. (Filled by the `collide` issue.)
