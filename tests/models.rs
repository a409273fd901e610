//! The behaviour of each model through the C ABI, on the one test host, in every FMI version
//! where it is not version-specific: the paper's controller, plant and their loop, the robots
//! from a URDF, the dependencies every description declares, and URDF files as users and
//! attackers hand them over.

mod host;

mod models {
    pub mod closed_loop;
    pub mod controller;
    pub mod dependencies;
    pub mod plant;
    pub mod robots;
    pub mod urdf_files;
    pub mod work_bound;
}
