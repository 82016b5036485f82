<?xml version="1.0" encoding="UTF-8" standalone="no"?><Uncertainty>
	<Type>Default</Type>
	<StochasticCoefficients>
		<!-- The paper's Table 4 (the original's elements; no stochastic wind model). -->
		<CD>0.2</CD>
		<CoP>0.1</CoP>
		<CN>0.1</CN>
		<CDd>0.1</CDd>
		<CDp>0.1</CDp>
		<LaunchDeclination>1</LaunchDeclination>
		<Thrust>0.01</Thrust>
		<LaunchAzimuth>1</LaunchAzimuth>
		<!-- Extension inputs (docs/statistics.md, "Any input"). -->
		<Inputs>
			<Input name="impulse" target="motor.impulse" distribution="normal" mean="1" sd="0.03"/>
			<Input name="burn_time" target="motor.burn_time" distribution="truncated_normal" mean="1" sd="0.05" low="0.9" high="1.1"/>
			<Input name="misalignment" target="motor.misalignment_deg" distribution="triangular" low="0" mode="0" high="0.25"/>
			<Input name="misalignment_roll" target="motor.misalignment_roll_deg" distribution="uniform" low="0" high="360"/>
			<Input name="deploy_delay" target="recovery.deploy_delay_s" distribution="uniform" low="0" high="1"/>
			<Input name="canopy_cd" target="recovery.canopy_cd" distribution="lognormal" mean="0" sd="0.08"/>
			<Input name="rail_length" target="launcher.rail_length_m" distribution="uniform" low="-0.1" high="0.1"/>
		</Inputs>
		<!-- A faster-burning grain gives a little more impulse. -->
		<Correlation inputs="impulse,burn_time">1,-0.5;-0.5,1;</Correlation>
	</StochasticCoefficients>
</Uncertainty>
