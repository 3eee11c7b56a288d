<!-- The V22 (2014 cooperative release) defaults, written out. tbots-sim uses the same values built in. -->
<Parameters SimTime="1800" CycleTime="50" KeyTime="1350"
            CompassNoise="2" BeaconNoise="2" ObstacleNoise="0.1" MotorsNoise="1.5"
            GPS="On" GPSLinNoise="0.5" GPSDirNoise="5" ScoreSensor="Off"
            NRequestsPerCycle="4"
            ObstacleRequestable="On" BeaconRequestable="On" GroundRequestable="On" CompassRequestable="On"
            CollisionRequestable="Off"
            ObstacleLatency="0" BeaconLatency="4" GroundLatency="0" CompassLatency="4" collisionLatency="0"
            BeaconAperture="3.141593"
            ReturnTimePenalty="25" ArrivalTimePenalty="100" CollisionWallPenalty="2" CollisionRobotPenalty="2"
            TargetReward="100" HomeReward="100"/>
