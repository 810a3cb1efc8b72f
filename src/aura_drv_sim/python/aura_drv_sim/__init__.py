"""Python helpers of the simulated DRV."""
